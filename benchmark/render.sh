#!/usr/bin/env bash
# Draws the report's pictures with f3d (off-screen, through xvfb-run):
#   - Figures 1 and 15 of Liu et al. 2015: an input with the faces at its NLD edges coloured, and its
#     Delaunay mesh with the new vertices' faces coloured (head.off: a scanned model; rotor.off: a
#     CAD model with long thin triangles);
#   - Figure 16: a simplified Delaunay-mesh sequence (the head's DM at four vertex counts).
#
#   benchmark/render.sh DELAUNAY_MESH DATA_DIR FIG_DIR [FRAGMENT.md]
#
# DELAUNAY_MESH is the built command-line tool (build/bin/delaunay_mesh), DATA_DIR the demo meshes
# (build/data/meshes), FIG_DIR where the PNGs go (benchmark/fig); FRAGMENT.md, if given, receives
# a markdown section showing them (image paths relative to FIG_DIR's parent).
#
# Needs f3d and xvfb-run, which this script does not install:
#   sudo apt-get install -y f3d xvfb
# (benchmark/make_report.sh installs them.) The colours come from the tool's --colored-ply files:
#   delaunay_mesh check IN --colored-ply in.ply             faces at NLD edges of IN: orange
#                                                           (non-flippable), purple (boundary), blue (flippable)
#   delaunay_mesh refine IN OUT --colored-ply out.ply       OUT: faces along the input's NLD edges in
#                                                           the same colours, other faces at new vertices light red
# drawn with f3d's direct RGB cell colours (--scalars=RGB --comp=-2 --cells).
set -euo pipefail

if [[ $# -lt 3 || $# -gt 4 ]]; then
  echo "usage: render.sh DELAUNAY_MESH DATA_DIR FIG_DIR [FRAGMENT.md]" >&2
  exit 2
fi
tool=$(realpath "$1")
data=$(realpath "$2")
mkdir -p "$3"
fig=$(realpath "$3")
fragment=${4:-}
for c in f3d xvfb-run; do
  if ! command -v "$c" >/dev/null; then
    echo "render.sh: $c is missing: sudo apt-get install -y f3d xvfb" >&2
    exit 1
  fi
done
[[ -x $tool ]] || { echo "render.sh: $tool is not executable" >&2; exit 1; }

work=$(mktemp -d "${TMPDIR:-/tmp}/dm_render.XXXXXX")
trap 'rm -rf "$work"' EXIT

# draw PLY PNG [extra f3d options...]: one picture, white background, edges shown.
draw() {
  local in=$1 out=$2
  shift 2
  xvfb-run -a f3d "$in" --output="$out" --resolution=800,620 --edges --bg-color=1,1,1 \
    --camera-view-angle=25 "$@" >"$work/f3d.log" 2>&1 || {
    echo "render.sh: f3d failed on $in:" >&2
    cat "$work/f3d.log" >&2
    exit 1
  }
  [[ -s $out ]] || { echo "render.sh: f3d wrote no $out" >&2; exit 1; }
  echo "  $out ($(($(stat -c %s "$out") / 1024)) KiB)"
}
colored=(--scalars=RGB --comp=-2 --cells)

declare -A summary
# Figures 1 and 15: input and Delaunay mesh.
for m in head rotor; do
  "$tool" check "$data/$m.off" --colored-ply "$work/${m}_input.ply" >"$work/check.txt" || [[ $? -eq 5 ]]
  "$tool" refine "$data/$m.off" "$work/${m}_dm.off" --colored-ply "$work/${m}_dm.ply" >"$work/refine_$m.txt"
  summary[$m]=$(sed -e 's/^refined [^:]*: //' -e 's/, [0-9.]* s -> .*//' "$work/refine_$m.txt")
  draw "$work/${m}_input.ply" "$fig/${m}_input.png" "${colored[@]}"
  draw "$work/${m}_dm.ply" "$fig/${m}_dm.png" "${colored[@]}"
done

# Figure 16: the head's Delaunay mesh simplified, four levels of one run.
levels=(2000 1000 500)
last=250
"$tool" simplify "$work/head_dm.off" "$work/head_s.off" --vertices "$last" \
  --levels "$(IFS=,; echo "${levels[*]}")" >"$work/simplify.txt"
dm_vertices=$(sed -n 's/.*-> \([0-9]*\) V.*/\1/p' "$work/refine_head.txt")
for n in "${levels[@]}"; do
  draw "$work/head_s_$n.off" "$fig/head_simplified_$n.png" --color=0.85,0.85,0.85
done
draw "$work/head_s.off" "$fig/head_simplified_$last.png" --color=0.85,0.85,0.85

if [[ -n $fragment ]]; then
  rel=$(basename "$fig")
  {
    echo "# Pictures (Figures 1, 15 and 16)"
    echo
    echo "Drawn by \`benchmark/render.sh\` with f3d from the files of \`delaunay_mesh check IN --colored-ply\` and"
    echo "\`delaunay_mesh refine IN OUT --colored-ply\`. Input (left): the faces at an NLD edge in orange"
    echo "(non-flippable), purple (boundary) or blue (flippable). Delaunay mesh (right): the faces along the"
    echo "input's NLD edges (now split) in the same colours, the other faces at a new vertex (splits of input"
    echo "edges that earlier splits made NLD) in light red. Same surface: every new vertex lies on an input edge."
    echo
    echo "| input | Delaunay mesh |"
    echo "| :---: | :---: |"
    for m in head rotor; do
      echo "| ![$m input]($rel/${m}_input.png) | ![$m Delaunay mesh]($rel/${m}_dm.png) |"
    done
    echo
    echo "- \`head.off\`: ${summary[head]}"
    echo "- \`rotor.off\` (CAD): ${summary[rotor]}"
    echo
    echo "A simplified Delaunay-mesh sequence (Figure 16): the head's Delaunay mesh ($dm_vertices vertices)"
    echo "simplified by \`delaunay_mesh simplify --vertices $last --levels $(IFS=,; echo "${levels[*]}")\` in one"
    echo "run; every level is a Delaunay mesh whose vertices are vertices of the input mesh or of its refinement."
    echo
    echo "| ${levels[0]} V | ${levels[1]} V | ${levels[2]} V | $last V |"
    echo "| :---: | :---: | :---: | :---: |"
    echo "| ![${levels[0]}]($rel/head_simplified_${levels[0]}.png) | ![${levels[1]}]($rel/head_simplified_${levels[1]}.png) | ![${levels[2]}]($rel/head_simplified_${levels[2]}.png) | ![$last]($rel/head_simplified_$last.png) |"
    echo
    echo "\`simplify\` said: $(sed -e 's/, [0-9.]* s -> .*//' -e 's/^simplified [^:]*: //' "$work/simplify.txt")"
    echo
  } >"$fragment"
  echo "  $fragment"
fi
