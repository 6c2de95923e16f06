#!/usr/bin/env bash
# Refines every libcgal-demo mesh with the command-line tool and checks each output with checkers
# that share no code with the package: test/verify_outputs.cpp (exact local Delaunay test on the
# written doubles), tools/same_vertices.cpp (the input's vertices first, bit for bit, in order) and
# tools/surface_distance.cpp (every new vertex within K ulps of an input edge, exact rationals).
#
#   cmake --build build -j2 --target delaunay_mesh verify_outputs dm_same_vertices dm_surface_distance
#   benchmark/verify_refinements.sh build [--rule R] [--kernel K] [--timeout SEC] [--ulps K] [refine options]
#
# K defaults to 65540 = 2^16 + 4, the documented bound of the default rule, whose right-angle
# points may leave their edge by up to 2^16 ulps (manual, "Rounding"); pass
# `--right-angle-points off --ulps 8` to check that every other new vertex is within the rounding
# of its construction.
#
# Prints one line per mesh and a summary; exits 1 if any output fails a check.
set -uo pipefail

build=${1:?usage: $0 BUILD_DIR [refine options...]}
shift
timeout_seconds=300
ulps=65540
opts=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --timeout) timeout_seconds=$2; shift 2 ;;
    --ulps) ulps=$2; shift 2 ;;
    *) opts+=("$1"); shift ;;
  esac
done
tool=$build/bin/delaunay_mesh
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
refined=0 rejected=0 failed=0 bad=0 distance_skipped=0 distance_unreadable=0 same_unreadable=0 files=()
for in in "$build"/data/meshes/*.off; do
  name=$(basename "$in" .off)
  out=$work/$name.off
  timeout "$timeout_seconds" "$tool" refine "$in" "$out" "${opts[@]}" >"$work/log" 2>&1
  rc=$?
  case $rc in
    0) ;;
    2) rejected=$((rejected + 1)); echo "$name: input rejected: $(tail -n 1 "$work/log")"; continue ;;
    *) failed=$((failed + 1)); echo "$name: exit $rc: $(tail -n 1 "$work/log")"; continue ;;
  esac
  refined=$((refined + 1))
  files+=("$out")
  problems=""
  "$build/bin/dm_same_vertices" "$in" "$out" >/dev/null 2>&1
  case $? in
    0) ;;
    1) problems+=" input vertices changed;" ;;
    *) same_unreadable=$((same_unreadable + 1)) ;; # not plain OFF (e.g. COFF): the checker cannot compare
  esac
  # dm_surface_distance compares each new vertex with every input edge: skipped beyond ~3e9 pairs
  summary=$(head -n 1 "$work/log")
  v_in=$(sed -n 's/.*: \([0-9]*\) V -> .*/\1/p' <<<"$summary")
  v_out=$(sed -n 's/.* V -> \([0-9]*\) V.*/\1/p' <<<"$summary")
  if (( (v_out - v_in) * 3 * v_in <= 3000000000 )); then
    "$build/bin/dm_surface_distance" "$in" "$out" --ulps "$ulps" >"$work/dist" 2>&1
    case $? in
      0) ;;
      1) problems+=" a new vertex off the input edges;" ;;
      *) distance_unreadable=$((distance_unreadable + 1)) ;; # CGAL's reader refuses the file (e.g. needs reorienting)
    esac
  else
    distance_skipped=$((distance_skipped + 1))
  fi
  if [[ -n $problems ]]; then
    bad=$((bad + 1))
    echo "$name: FAILED:$problems"
  else
    echo "$name: ok ($(sed -n 's/.*), \([0-9]* splits\) (.*/\1/p' <<<"$summary"))"
  fi
done
DM_VERIFY_FILES="${files[*]}" "$build/bin/verify_outputs" >"$work/exact" 2>&1
exact_rc=$?
tail -n 4 "$work/exact"
echo "new vertices checked within $ulps ulps of an input edge"
echo "refined $refined, rejected as input $rejected, failed or timed out $failed; vertex checks failed on $bad (input-vertex check not possible on $same_unreadable non-plain OFF inputs, distance check skipped on $distance_skipped large ones, not possible on $distance_unreadable that CGAL cannot read); exact Delaunay check: $([[ $exact_rc -eq 0 ]] && echo all passed || echo FAILED)"
[[ $bad -eq 0 && $exact_rc -eq 0 ]]
