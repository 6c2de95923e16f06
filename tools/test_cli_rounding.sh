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
# Issue 10: a cap triangle (apex 1e-10 off its long side) and a needle (length 1e6, height 1e-9)
# under a fixed rotation and a translation (general position): rounded points cannot make their sharp corners
# Delaunay, so refine must end at once with exit 3 and say why (it ran past 120 s with epeck);
# unrotated, their feet are doubles and one split makes them Delaunay.
triangle() { # NAME LENGTH HEIGHT ROTATE
  awk -v L=$2 -v H=$3 -v rot=$4 'BEGIN {
    a = 0.3; b = -0.5; c = 0.7; d = 0.4; n = sqrt(a*a + b*b + c*c + d*d); a /= n; b /= n; c /= n; d /= n;
    R[0,0] = 1 - 2*(c*c + d*d); R[0,1] = 2*(b*c - a*d); R[0,2] = 2*(b*d + a*c);
    R[1,0] = 2*(b*c + a*d); R[1,1] = 1 - 2*(b*b + d*d); R[1,2] = 2*(c*d - a*b);
    R[2,0] = 2*(b*d - a*c); R[2,1] = 2*(c*d + a*b); R[2,2] = 1 - 2*(b*b + c*c);
    x[0] = 0; y[0] = 0; x[1] = L; y[1] = 0; x[2] = 0.375 * L; y[2] = H;
    print "OFF"; print "3 1 0";
    for(i = 0; i < 3; ++i) {
      p[0] = x[i]; p[1] = y[i]; p[2] = 0;
      if(rot) printf "%.17g %.17g %.17g\n", R[0,0]*p[0] + R[0,1]*p[1] + 0.3 * L, R[1,0]*p[0] + R[1,1]*p[1] - 0.7 * L,
                     R[2,0]*p[0] + R[2,1]*p[1] + 0.2 * L;
      else printf "%.17g %.17g %.17g\n", p[0], p[1], p[2];
    }
    print "3 0 1 2" }' > $1.off
}
triangle cap 1 1e-10 1; triangle needle 1e6 1e-9 1; triangle cap_axes 1 1e-10 0; triangle needle_axes 1e6 1e-9 0
for input in cap needle; do
  for kernel in epeck epick; do
    timeout 60 "$tool" refine $input.off ${input}_$kernel.off --kernel $kernel > refine.log 2>&1
    rc=$?
    if [ $rc -ne 3 ]; then
      fail "rotated $input $kernel: exit $rc, not 3: $(cat refine.log)"; continue
    fi
    grep -q "boundary corner" refine.log || fail "rotated $input $kernel: the message does not name the corner: $(cat refine.log)"
    if [ $kernel = epeck ]; then advice="cannot be written to a file of doubles"; else advice="An exact-constructions kernel"; fi
    grep -q "$advice" refine.log || fail "rotated $input $kernel: the message does not say \"$advice\": $(cat refine.log)"
    [ -e ${input}_$kernel.off ] && fail "rotated $input $kernel: an output was written"
    echo "ok: rotated $input $kernel: exit 3 at once"
  done
  for kernel in epeck epick; do
    out=${input}_axes_$kernel.off
    if ! timeout 60 "$tool" refine ${input}_axes.off $out --kernel $kernel > refine.log 2>&1; then
      fail "unrotated $input $kernel: refine failed: $(cat refine.log)"; continue
    fi
    "$tool" check $out > /dev/null 2>&1 || fail "unrotated $input $kernel: the written file is not a Delaunay mesh"
    [ "$(sed -n 2p $out | cut -d' ' -f1)" = 4 ] || fail "unrotated $input $kernel: not one split: $(sed -n 2p $out)"
    echo "ok: unrotated $input $kernel: one split"
  done
done

echo "$failures failed"
[ $failures -eq 0 ]
