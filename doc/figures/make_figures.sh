#!/bin/sh
# Regenerates the PNG figures of the user manual (doc/Delaunay_mesh/fig/) from libcgal-demo meshes.
# Needs g++, CGAL, f3d and xvfb (`apt-get install -y f3d xvfb`). Run from the repository's root,
# after a CMake configure of BUILD (default: build) has extracted the meshes:
#
#   doc/figures/make_figures.sh [BUILD]
set -e
BUILD=${1:-build}
MESHES=$BUILD/data/meshes
FIG=doc/Delaunay_mesh/fig
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

g++ -O2 -std=c++17 -DNDEBUG -frounding-math -Iinclude doc/figures/make_figure_meshes.cpp \
    -o "$WORK/make_figure_meshes" -lgmp -lmpfr
"$WORK/make_figure_meshes" "$MESHES/cow.off" "$WORK/cow"
"$WORK/make_figure_meshes" "$MESHES/armadillo.off" "$WORK/armadillo" 5000 1000

render() { # IN.ply OUT.png RESOLUTION VIEW_ANGLE [f3d options]
  in=$1; out=$2; res=$3; angle=$4; shift 4
  xvfb-run -a f3d "$in" --output="$out" --resolution="$res" --edges --scalars=RGB --cells --comp=-2 \
      --bg-color=1,1,1 --camera-view-angle="$angle" "$@" > /dev/null 2>&1
  echo "$out: $(wc -c < "$out") bytes"
}
render "$WORK/cow_input.ply" $FIG/cow_input.png 640,480 18
render "$WORK/cow_dm.ply" $FIG/cow_dm.png 640,480 18
render "$WORK/cow_dm.ply" $FIG/delaunay_mesh_small.png 240,180 18
zoom="--camera-position=0.32,0.12,1.1 --camera-focal-point=0.32,0.12,0 --camera-view-up=0,1,0"
render "$WORK/cow_input.ply" $FIG/cow_input_zoom.png 480,400 17 $zoom
render "$WORK/cow_dm.ply" $FIG/cow_dm_zoom.png 480,400 17 $zoom
render "$WORK/cow_dm_dyer.ply" $FIG/cow_dm_dyer_zoom.png 480,400 17 $zoom
render "$WORK/armadillo_5000.ply" $FIG/armadillo_5000.png 480,600 24 --camera-azimuth-angle=180
render "$WORK/armadillo_1000.ply" $FIG/armadillo_1000.png 480,600 24 --camera-azimuth-angle=180

# The geodesic Voronoi cells before and after Algorithm 1 (the paper's Figure 6), on a flat patch
# seen from its normal: the coloured PLYs of examples/voronoi_construction.cpp.
g++ -O2 -std=c++17 -DNDEBUG -frounding-math -Iinclude -DDELAUNAY_MESH_DATA_DIR="\"$MESHES\"" \
    examples/voronoi_construction.cpp -o "$WORK/voronoi_construction" -lgmp -lmpfr
"$WORK/voronoi_construction" "$MESHES/patch-23.off" --ply "$WORK/voronoi" > /dev/null
patch_view="--camera-position=50,-250,83.3 --camera-focal-point=50,50,83.3 --camera-view-up=0,0,1"
for s in before after; do
  xvfb-run -a f3d "$WORK/voronoi_$s.ply" --output=$FIG/voronoi_$s.png --resolution=800,290 --scalars=RGB \
      --comp=-2 --cells --bg-color=1,1,1 --camera-view-angle=7.4 $patch_view > /dev/null 2>&1
  echo "$FIG/voronoi_$s.png: $(wc -c < $FIG/voronoi_$s.png) bytes"
done
