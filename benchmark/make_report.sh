#!/usr/bin/env bash
# Rebuilds every table and figure of benchmark/RESULTS.md in one run (from the source directory):
#
#   benchmark/make_report.sh [--build DIR] [--quick]
#
# 1. installs what is missing, with apt-get (through sudo when not root): the build dependencies
#    (cmake g++ make libcgal-dev libcgal-demo libeigen3-dev libboost-dev) and the plot and render
#    tools (gnuplot-nox, f3d, xvfb);
# 2. configures DIR (default: build) in Release, benchmarks on, tests off, and builds the tool and
#    the benchmark programs (-j2);
# 3. runs, each writing a markdown fragment into DIR/report/ and its figures into benchmark/fig/:
#      refine_benchmark        refine_to_delaunay_mesh() on 13 demo meshes, rules, orders, kernels
#      simplify_benchmark      simplify_delaunay_mesh() vs CGAL Garland-Heckbert (needs Eigen)
#      payoff_benchmark        heat geodesics and harmonic maps on input vs Delaunay mesh (if built)
#      split_ratio_benchmark   Figure 12a over all demo meshes
#      anisotropy_benchmark    Figure 18
#      scale_benchmark         0.1 M to 2 M vertices: time, peak memory, the 2 M / 2 GiB requirement
#      render.sh               Figures 1, 15, 16 with f3d
# 4. assembles benchmark/RESULTS.md: a header (date, machine, command), a table of contents, then
#    every fragment (its headings one level down).
#
# --quick: small sizes and few repeats (a smoke test of the whole pipeline; not the report's numbers).
# It took 17 min on 2 shared cores, builds included (most of it scale_benchmark: the 1 M and 2 M
# simplifications and CGAL's Heat_method_3 factorizations). A program that fails is reported in
# RESULTS.md and the script goes on; its exit status is then 1.
set -uo pipefail

build=build
quick=0
while [[ $# -gt 0 ]]; do
  case $1 in
    --build) build=$2; shift 2 ;;
    --build=*) build=${1#--build=}; shift ;;
    --quick) quick=1; shift ;;
    -h|--help) sed -n '2,/^set -uo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "make_report.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done

src=$(cd "$(dirname "$0")/.." && pwd)
cd "$src"
fig=benchmark/fig
mkdir -p "$fig"
start=$(date +%s)
date_utc=$(date -u '+%Y-%m-%d %H:%M UTC')
command_line="benchmark/make_report.sh"
[[ $build != build ]] && command_line+=" --build $build"
[[ $quick -eq 1 ]] && command_line+=" --quick"

# --- 1. packages --------------------------------------------------------------------------------
sudo=""
if [[ $(id -u) -ne 0 ]]; then
  sudo=$(command -v sudo) || { echo "make_report.sh: not root and no sudo: install the packages by hand" >&2; sudo=""; }
fi
missing=()
for p in cmake g++ make libcgal-dev libcgal-demo libeigen3-dev libboost-dev; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
command -v gnuplot >/dev/null || missing+=(gnuplot-nox)
command -v f3d >/dev/null || missing+=(f3d)
command -v xvfb-run >/dev/null || missing+=(xvfb)
if [[ ${#missing[@]} -gt 0 ]]; then
  echo "== installing ${missing[*]}"
  $sudo apt-get update && $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}" ||
    echo "make_report.sh: could not install ${missing[*]}; going on" >&2
fi

# --- 2. build -----------------------------------------------------------------------------------
echo "== configuring and building in $build"
log=$(mktemp "${TMPDIR:-/tmp}/dm_configure.XXXXXX")
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DDELAUNAY_MESH_BUILD_TESTS=OFF \
  -DDELAUNAY_MESH_BUILD_BENCHMARKS=ON -DDELAUNAY_MESH_BUILD_EXAMPLES=ON >"$log" 2>&1 ||
  { cat "$log" >&2; rm -f "$log"; echo "make_report.sh: cmake failed" >&2; exit 1; }
rm -f "$log"
# The targets this checkout has (the Makefile generator's "help"; with another generator, all).
available=$(cmake --build "$build" --target help 2>/dev/null | sed -n 's/^\.\.\. \([a-z_]*\).*/\1/p')
has_target() { [[ -z $available ]] || grep -qx "$1" <<<"$available"; }
targets=()
for t in delaunay_mesh refine_benchmark simplify_benchmark payoff_benchmark split_ratio_benchmark \
         anisotropy_benchmark scale_benchmark; do
  has_target "$t" && targets+=("$t")
done
cmake --build "$build" -j2 --target "${targets[@]}" || { echo "make_report.sh: the build failed" >&2; exit 1; }
bin=$build/bin
out=$build/report
mkdir -p "$out"

# --- 3. the programs ----------------------------------------------------------------------------
status=0
declare -A note
# run NAME FRAGMENT COMMAND...: runs COMMAND (its log in $out/NAME.log), notes a failure.
run() {
  local name=$1 fragment=$2
  shift 2
  local t0=$(date +%s) rc=0
  echo "== $name"
  "$@" >"$out/$name.stdout" 2>"$out/$name.log" || rc=$?
  local t=$(( $(date +%s) - t0 ))
  if [[ $rc -ne 0 ]]; then
    status=1
    note[$name]="exit status $rc after $t s (log: \`$out/$name.log\`)"
    echo "   $name: exit status $rc (see $out/$name.log)"
  else
    note[$name]="ok, $t s"
  fi
  [[ -s $fragment ]] || note[$name]+="; no fragment written"
}
skip() { note[$1]="not built: $2"; echo "== $1: skipped ($2)"; }

rm -f "$out"/*.md
if [[ $quick -eq 1 ]]; then
  refine_args=(--repeat 1 elephant fandisk)
  simplify_args=(--repeat 1 fandisk)
  aniso_args=(--vertices 3000)
  scale_args=(--sizes 20000,50000 --idt-memory-limit 4096)
else
  refine_args=()
  simplify_args=()
  aniso_args=()
  scale_args=()
fi
has_target refine_benchmark &&
  run refine_benchmark "$out/refine.md" "$bin/refine_benchmark" --out "$out/refine.md" "${refine_args[@]}"
if has_target simplify_benchmark; then
  run simplify_benchmark "$out/simplify.md" "$bin/simplify_benchmark" --out "$out/simplify.md" \
    --png "$fig/simplify_error.png" --plot-data "$out/simplify_error.dat" "${simplify_args[@]}"
else
  skip simplify_benchmark "needs Eigen 3.3"
fi
if has_target payoff_benchmark; then
  run payoff_benchmark "$out/payoff.md" "$bin/payoff_benchmark" --out "$out/payoff.md"
else
  skip payoff_benchmark "no such target in this checkout (or no Eigen)"
fi
run split_ratio_benchmark "$out/split_ratio.md" "$bin/split_ratio_benchmark" --out "$out/split_ratio.md" \
  --png "$fig/split_ratio.png" --plot-data "$out/split_ratio.dat"
run anisotropy_benchmark "$out/anisotropy.md" "$bin/anisotropy_benchmark" --out "$out/anisotropy.md" \
  --png "$fig/anisotropy.png" --plot-data "$out/anisotropy.dat" "${aniso_args[@]}"
run scale_benchmark "$out/scale.md" "$bin/scale_benchmark" --out "$out/scale.md" \
  --png "$fig/scale.png" --plot-data "$out/scale.dat" "${scale_args[@]}"
run render "$out/pictures.md" bash benchmark/render.sh "$bin/delaunay_mesh" "$build/data/meshes" "$fig" "$out/pictures.md"

# --- 4. RESULTS.md ------------------------------------------------------------------------------
# The first heading of a fragment, and how many '#' to add to its headings so that it becomes "##".
title_of() { sed -n '/^#/{s/^#* //p;q}' "$1"; }
shift_of() {
  local level
  level=$(sed -n '/^#/{s/^\(#*\).*/\1/p;q}' "$1")
  printf '%*s' $((2 - ${#level} < 0 ? 0 : 2 - ${#level})) '' | tr ' ' '#'
}
# GitHub's anchor of a heading: lower case, punctuation dropped, spaces to hyphens.
anchor() { sed -e 's/`//g' | tr '[:upper:]' '[:lower:]' | sed -e 's/[^[:alnum:] _-]//g' -e 's/ /-/g'; }
sections=(refine simplify payoff split_ratio anisotropy scale pictures)
declare -A program=([refine]=refine_benchmark [simplify]=simplify_benchmark [payoff]=payoff_benchmark
  [split_ratio]=split_ratio_benchmark [anisotropy]=anisotropy_benchmark [scale]=scale_benchmark [pictures]=render)
cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)
mem=$(awk '/^MemTotal/ {printf "%.1f GiB", $2 / 1048576}' /proc/meminfo)
revision=$(git log -1 --format='%h (%s)' 2>/dev/null || echo "not a git checkout")
dirty=$(git status --porcelain -- include 2>/dev/null)
elapsed=$(( $(date +%s) - start ))
results=benchmark/RESULTS.md
{
  echo "# Delaunay_mesh benchmark report"
  echo
  echo "Every table and figure below comes from one run of"
  echo
  echo '```sh'
  echo "$command_line"
  echo '```'
  echo
  echo "(from the source directory; it installs what is missing, builds in \`$build\`, runs the programs"
  echo "and writes this file and \`benchmark/fig/\`)."
  echo
  echo "- Date: started $date_utc, $((elapsed / 60)) min in all"
  echo "- Machine: \`nproc\` = $(nproc), CPU: $cpu, memory $mem; load average $(cut -d' ' -f1-3 /proc/loadavg) at the end"
  echo "- Package revision: \`$revision\`${dirty:+, with uncommitted changes in include/}"
  [[ $quick -eq 1 ]] && echo "- **--quick: small sizes and one repeat, a smoke test; not the report's numbers**"
  echo
  echo "Each section is the fragment one program wrote, with its own header (its reproduce command, the"
  echo "load of the machine while it ran). The machine is shared: times vary by up to 2× between runs."
  echo
  echo "## Contents"
  echo
  for s in "${sections[@]}"; do
    f=$out/$s.md
    name=${program[$s]}
    if [[ -s $f ]]; then
      title=$(title_of "$f")
      echo "- [$title](#$(anchor <<<"$title")) — \`$name\`: ${note[$name]:-}"
    else
      echo "- \`$name\`: ${note[$name]:-not run}"
    fi
  done
  echo
  for s in "${sections[@]}"; do
    f=$out/$s.md
    [[ -s $f ]] || continue
    # Headings one level down; figures (by file name) from benchmark/fig/; the simplification
    # report is a section here.
    simplify_title=$( [[ -s $out/simplify.md ]] && title_of "$out/simplify.md")
    sed -e "s/^#/$(shift_of "$f")#/" \
        -e 's#](\([A-Za-z0-9_.-]*\.png\))#](fig/\1)#g' \
        -e "s#\[SIMPLIFY_RESULTS.md\](SIMPLIFY_RESULTS.md)#[the simplification section](\#$(anchor <<<"$simplify_title"))#g" \
        "$f"
    echo
  done
} >"$results.partial"
mv "$results.partial" "$results"
echo "== $results written ($(wc -l <"$results") lines, $elapsed s); figures in $fig/"
for s in "${sections[@]}"; do
  echo "   ${program[$s]}: ${note[${program[$s]}]:-not run}"
done
exit $status
