#!/usr/bin/env bash
# Installs the Debian packages the workbench needs to build, run and test, when missing.
# As root it calls apt-get directly, otherwise through sudo. Extra package names may be passed.
# --with-octave adds GNU Octave and its control package, which the test of the exported
# MATLAB/Octave script (label octave) runs.
# --with-tex adds pdflatex (texlive-latex-recommended), which the test of the report's editable
# report.tex (label tex) compiles it with.
# libqpdf-dev puts the course's cover page in front of the report (report --cover).
# desktop-file-utils and appstream validate the packaging metadata, poppler-utils' pdftotext
# reads the report's PDF back (tests). ccache is not installed here: the build uses it when
# present, but on a first build it only costs (hashing the precompiled headers: 8 min 25 s
# instead of 6 min 3 s for the program on 2 cores).
set -euo pipefail
extra=()
for argument in "$@"; do
  case "$argument" in
    --with-octave) extra+=(octave octave-control) ;;
    --with-tex) extra+=(texlive-latex-recommended) ;;
    *) extra+=("$argument") ;;
  esac
done
packages=(cmake g++ make pkg-config qt6-base-dev qt6-svg-dev libqcustomplot-dev libeigen3-dev
          libmatio-dev nlohmann-json3-dev libqpdf-dev desktop-file-utils appstream poppler-utils
          ${extra[@]+"${extra[@]}"})
missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "Installing missing Debian packages: ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
$sudo apt-get update
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
