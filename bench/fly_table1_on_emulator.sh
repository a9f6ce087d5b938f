#!/bin/sh
# Issue 24's measure over real sockets: each Table 1 row flown by `ardrone-lab fly` against
# `ardrone-lab emulate` (its defaults: the shipped model, altimeter seed 1), RUNS times, each
# emulated flight scored against the real flight of its gain by emulated_flights_figure (the fit
# of the height change after the 15 s step, core/emulator/flight_likeness.h). Every run is
# another draw: the take-off's timing shifts which packet each noise and stale draw falls on.
# The emulator binds ports the system picks (never 5554/5556); nothing else is needed.
# usage: bench/fly_table1_on_emulator.sh [RUNS] [OUTDIR]   (default 1 run into a temporary folder)
#   needs build/bin/ardrone-lab and build/bin/emulated_flights_figure (-DARDRONE_BUILD_BENCH=ON)
#   and the course's flights in ../shared/flight-data (or FLIGHTS=DIR)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
bin=$here/../build/bin
flights=${FLIGHTS:-$here/../../shared/flight-data}
runs=${1:-1}
out=${2:-$(mktemp -d)}
for tool in ardrone-lab emulated_flights_figure; do
    [ -x "$bin/$tool" ] || { echo "fly_table1_on_emulator.sh: $bin/$tool not found (configure with -DARDRONE_BUILD_BENCH=ON and build it)" >&2; exit 2; }
done
[ -d "$flights" ] || { echo "fly_table1_on_emulator.sh: $flights: no such folder (set FLIGHTS=DIR)" >&2; exit 2; }
mkdir -p "$out"

# k_p, steps, flight name, fly --duration [s]: 0.5 s past the real flight's identification end
rows="0.5 5:1.0,15:1.0 0_5_1_0 38
1.0 5:1.0,15:0.5 1_0_0_5 27.5
2.4 5:1.0,15:0.25 2_4_0_25 28
3.2 5:1.0,15:0.2 3_2_0_2 32.5"

run=1
while [ "$run" -le "$runs" ]; do
    dir=$out/run$run
    mkdir -p "$dir"
    pairs=""
    while read -r kp steps name duration; do
        "$bin/ardrone-lab" emulate --navdata-port 0 --at-port 0 > "$dir/emulate-$name.log" 2>&1 &
        emulator=$!
        ports=""
        tries=0
        while [ -z "$ports" ] && [ "$tries" -lt 100 ]; do # the first line names the bound ports
            ports=$(sed -n 's/.*navdata \([0-9]*\)\/udp, AT \([0-9]*\)\/udp.*/\1 \2/p' "$dir/emulate-$name.log")
            tries=$((tries + 1))
            [ -n "$ports" ] || sleep 0.1
        done
        [ -n "$ports" ] || { kill "$emulator"; echo "emulate did not start: $dir/emulate-$name.log" >&2; exit 1; }
        set -- $ports
        "$bin/ardrone-lab" fly --address 127.0.0.1 --navdata-port "$1" --at-port "$2" --kp "$kp" \
            --steps "$steps" --duration "$duration" --record "$dir/fly-$name" > "$dir/fly-$name.log" 2>&1 ||
            { kill "$emulator"; echo "fly failed: $dir/fly-$name.log" >&2; exit 1; }
        kill "$emulator"
        wait "$emulator" 2>/dev/null || true
    done <<ROWS
$rows
ROWS
    for name in 0_5_1_0 1_0_0_5 2_4_0_25 3_2_0_2; do
        pairs="$pairs $flights/height_step_$name.mat $dir/fly-$name.mat"
    done
    # shellcheck disable=SC2086 # the pairs are separate arguments
    "$bin/emulated_flights_figure" "$dir/emulated-flights.png" $pairs > "$dir/fits.md"
    echo "run $run ($dir):"
    cat "$dir/fits.md"
    run=$((run + 1))
done

# Over the runs, per row: the fits, their median and how many reach the issue's bar.
cat "$out"/run*/fits.md | awk -F'|' '
    $2 ~ /^ *[0-9.]+ *$/ {
        kp = $2 + 0
        if (!(kp in fit)) order[++rows] = kp
        fit[kp] = fit[kp] " " ($3 + 0); bar[kp] = $4 + 0; over[kp] += ($5 ~ /yes/)
    }
    END {
        print "| k_p | fits over the runs [%] | median [%] | runs at or over the bar |"
        print "|---|---|---|---|"
        for (r = 1; r <= rows; ++r) {
            kp = order[r]
            n = split(fit[kp], f, " ")
            for (i = 1; i <= n; ++i) for (j = i + 1; j <= n; ++j) if (f[j] < f[i]) { t = f[i]; f[i] = f[j]; f[j] = t }
            median = n % 2 ? f[(n + 1) / 2] : (f[n / 2] + f[n / 2 + 1]) / 2 # of the 3-decimal fits
            list = f[1]; for (i = 2; i <= n; ++i) list = list ", " f[i]
            printf "| %.1f | %s | %.3f | %d of %d (bar %g) |\n", kp, list, median, over[kp], n, bar[kp]
        }
    }'
