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
case $runs in '' | *[!0-9]* | 0) echo "fly_table1_on_emulator.sh: RUNS must be a whole number >= 1 (got '$runs')" >&2; exit 2 ;; esac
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

emulator=""
trap 'if [ -n "$emulator" ]; then kill "$emulator" 2>/dev/null || :; fi' EXIT INT TERM

run=1
while [ "$run" -le "$runs" ]; do
    dir=$out/run$run
    mkdir -p "$dir"
    while read -r kp steps name duration; do
        log=$dir/emulate-$name.log
        : > "$log"
        # --duration: the emulator stops by itself 30 s after the flight should have ended
        "$bin/ardrone-lab" emulate --navdata-port 0 --at-port 0 \
            --duration "$(awk "BEGIN { print $duration + 30 }")" > "$log" 2>&1 &
        emulator=$!
        ports=""
        tries=0
        while [ -z "$ports" ] && [ "$tries" -lt 100 ]; do # its first line names the bound ports
            ports=$(sed -n 's/.*navdata \([0-9]*\)\/udp, AT \([0-9]*\)\/udp.*/\1 \2/p' "$log")
            tries=$((tries + 1))
            [ -n "$ports" ] || sleep 0.1
        done
        if [ -z "$ports" ]; then
            echo "fly_table1_on_emulator.sh: emulate did not start: $log" >&2
            exit 1
        fi
        navdataPort=${ports% *}
        atPort=${ports#* }
        if ! "$bin/ardrone-lab" fly --address 127.0.0.1 --navdata-port "$navdataPort" \
            --at-port "$atPort" --kp "$kp" --steps "$steps" --duration "$duration" \
            --record "$dir/fly-$name" > "$dir/fly-$name.log" 2>&1; then
            echo "fly_table1_on_emulator.sh: fly failed: $dir/fly-$name.log" >&2
            exit 1
        fi
        kill "$emulator" 2>/dev/null || :
        wait "$emulator" 2>/dev/null || :
        emulator=""
    done <<ROWS
$rows
ROWS
    set --
    for name in 0_5_1_0 1_0_0_5 2_4_0_25 3_2_0_2; do
        set -- "$@" "$flights/height_step_$name.mat" "$dir/fly-$name.mat"
    done
    "$bin/emulated_flights_figure" "$dir/emulated-flights.png" "$@" > "$dir/fits.md"
    echo "run $run ($dir):"
    cat "$dir/fits.md"
    run=$((run + 1))
done

# Over the runs, per row: the fits, their median and how many reach the issue's bar.
run=1
while [ "$run" -le "$runs" ]; do
    cat "$out/run$run/fits.md"
    run=$((run + 1))
done | awk -F'|' '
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
            list = sprintf("%.3f", f[1]); for (i = 2; i <= n; ++i) list = list sprintf(", %.3f", f[i])
            printf "| %.1f | %s | %.3f | %d of %d (bar %g) |\n", kp, list, median, over[kp], n, bar[kp]
        }
    }'
