#!/bin/sh
# The animated GIF against its floor, measured in one run (README, Animations): the same
# 90-frame 640x360 gunner sweep written as PNG frames (today's sweep) and as one GIF, each
# five times; prints the median wall times, their ratio and the GIF's size.
#   tests/bench/gif_bench.sh [path/to/gimbal-lab]
set -eu
exe=${1:-./build/gimbal-lab}
state=$(dirname "$0")/../../assets/animations/gunner-sweep.json
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sweep="--state $state --sweep elevation:0:89:1 --width 640 --height 360"
median() { sort -n | sed -n 3p; }
seconds() {  # wall time of the command, in seconds
  start=$(date +%s.%N)
  "$@" > /dev/null
  end=$(date +%s.%N)
  awk "BEGIN { print $end - $start }"
}
png=$(for i in 1 2 3 4 5; do rm -rf "$work/frames"; seconds $exe snapshot $sweep -o "$work/frames/"; done | median)
gif=$(for i in 1 2 3 4 5; do seconds $exe snapshot $sweep -o "$work/sweep.gif"; done | median)
bytes=$(stat -c %s "$work/sweep.gif")
printf 'PNG frames %.2f s, GIF %.2f s: %.2fx; the GIF is %d KiB (90 frames, 640x360)\n' \
  "$png" "$gif" "$(awk "BEGIN { print $gif / $png }")" $((bytes / 1024))
