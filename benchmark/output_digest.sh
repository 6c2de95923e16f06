#!/usr/bin/env bash
# Prints a digest of what the command-line tool makes of a fixed set of libcgal-demo meshes: for
# each mesh and configuration, the split and flip counts (or removal counts) and the SHA-256 of the
# output file. Two builds whose digests are equal wrote the same bytes: the check that a refactoring
# changed no behaviour (issue 11). Timings are left out on purpose.
#
#   benchmark/output_digest.sh TOOL DATA_DIR > digest.txt
#   diff digest-before.txt digest-after.txt        # empty: identical outputs
#
# TOOL is a delaunay_mesh binary (e.g. build/bin/delaunay_mesh), DATA_DIR the libcgal-demo meshes
# (e.g. build/data/meshes). About two minutes on two cores.
set -uo pipefail

if [[ $# -ne 2 ]]; then
  echo "usage: $0 TOOL DATA_DIR" >&2
  exit 1
fi
tool=$1
data=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# organic, CAD, with boundary, and the meshes of the issues' tables
meshes=(elephant elephant-with-holes fandisk cow homer triceratops mech-holes-shark lion-head
        blade anchor rotor handle pinion_small cheese cylinder bunny00 sphere)

field() { # field NAME FILE.json: the integer value of "NAME" in a --stats report
  sed -n "s/^ *\"$1\": \([0-9]*\),\{0,1\}$/\1/p" "$2" | head -n 1
}

digest() { # digest LABEL OUT JSON FIELD...: one line
  local label=$1 out=$2 json=$3
  shift 3
  local line=$label
  for f in "$@"; do
    line+=" $f=$(field "$f" "$json")"
  done
  echo "$line sha256=$(sha256sum "$out" | cut -c1-16)"
}

for m in "${meshes[@]}"; do
  in="$data/$m.off"
  [[ -f $in ]] || { echo "$m: missing"; continue; }
  for rule in geometry adaptive dyer midpoint; do
    for order in stack queue; do
      out="$work/$m-$rule-$order.off" json="$work/$m-$rule-$order.json"
      if timeout 120 "$tool" refine "$in" "$out" --rule "$rule" --order "$order" --stats "$json" >/dev/null 2>"$work/err"; then
        digest "refine $m --rule $rule --order $order" "$out" "$json" splits flips candidate_misses
      else
        echo "refine $m --rule $rule --order $order: exit $? $(head -c 200 "$work/err")"
      fi
    done
  done
  out="$work/$m-epeck.off" json="$work/$m-epeck.json"
  if timeout 120 "$tool" refine "$in" "$out" --kernel epeck --stats "$json" >/dev/null 2>"$work/err"; then
    digest "refine $m --kernel epeck" "$out" "$json" splits flips
  else
    echo "refine $m --kernel epeck: exit $? $(head -c 200 "$work/err")"
  fi
  dm="$work/$m-geometry-stack.off"
  if [[ -f $dm ]]; then
    n=$(( $(sed -n '2p' "$dm" | cut -d' ' -f1) / 2 ))
    out="$work/$m-simplified.off" json="$work/$m-simplified.json"
    if timeout 120 "$tool" simplify "$dm" "$out" --vertices "$n" --stats "$json" >/dev/null 2>"$work/err"; then
      digest "simplify $m --vertices $n" "$out" "$json" output_vertices type_I_removals type_II_removals
    else
      echo "simplify $m --vertices $n: exit $? $(head -c 200 "$work/err")"
    fi
  fi
done
