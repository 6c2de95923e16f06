#!/usr/bin/env bash
# Item 1 of issue 15: what `refine` writes is the rounding of points exactly on the input edges.
# usage: test_cli_rounding.sh DELAUNAY_MESH DM_SURFACE_DISTANCE DATA_DIR WORK_DIR
# A bumpy 31 x 31 grid of edges ~4e-6, translated by (1e8, -1e8, 3e8) (0.5 ulp at 3e8 is ~3e-8,
# 1 % of an edge), and a libcgal-demo mesh translated likewise: with --kernel epeck every new vertex
# must be within half an ulp (per coordinate) of an input edge, with epick within 5 ulp, the
# written file must pass `check`, and the summary must state the largest distance.
set -u
tool=$1; distance=$2; data=$3; work=$4
mkdir -p "$work" && cd "$work" || exit 1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

awk 'BEGIN {
  n = 31; h = 4e-6; srand(1);
  print "OFF"; print n * n, 2 * (n - 1) * (n - 1), 0;
  for(j = 0; j < n; ++j) for(i = 0; i < n; ++i)
    printf "%.17g %.17g %.17g\n", i * h + 1e8, j * h - 1e8, h * 0.8 * sin(i * 1.3) * cos(j * 0.7) + h * 0.3 * rand() + 3e8;
  for(j = 0; j < n - 1; ++j) for(i = 0; i < n - 1; ++i) {
    a = j * n + i; b = a + 1; c = a + n; d = c + 1;
    if((i + j) % 2) { print 3, a, b, d; print 3, a, d, c } else { print 3, a, b, c; print 3, b, d, c }
  } }' > grid.off
# elephant moved far from the origin: its coordinates keep few of their bits above the ulp of 3e6.
awk 'BEGIN { state = 0 }
     /^[ \t]*(#|$)/ { next }
     state == 0 { print; state = 1; next }
     state == 1 { print; nv = $1; state = 2; next }
     state == 2 && nv > 0 { printf "%.17g %.17g %.17g\n", $1 + 1e6, $2 - 2e6, $3 + 3e6; --nv; next }
     { print }' "$data/elephant.off" > elephant_far.off

for input in grid elephant_far; do
  for kernel in epeck epick; do
    ulps=0.5; [ $kernel = epick ] && ulps=5
    out=${input}_$kernel.off
    if ! "$tool" refine $input.off $out --kernel $kernel > refine.log 2>&1; then
      fail "$input $kernel: refine failed: $(cat refine.log)"; continue
    fi
    grep -q "new vertices: at most" refine.log || fail "$input $kernel: the summary does not state the distance"
    "$tool" check $out > /dev/null 2>&1 || fail "$input $kernel: the written file is not a Delaunay mesh"
    if "$distance" $input.off $out --ulps $ulps > distance.log 2>&1; then
      echo "ok: $input $kernel: $(cat distance.log)"
    else
      fail "$input $kernel: $(cat distance.log)"
    fi
  done
done
echo "$failures failed"
[ $failures -eq 0 ]
