#!/usr/bin/env bash
# Tests of the command-line tool (registered as the CTest test `cli`).
#   test_cli.sh DELAUNAY_MESH DM_SAME_VERTICES DATA_DIR WORK_DIR
# Exit codes, error messages, that OUT is never written on error, refine + check on the demo
# meshes, that input coordinates survive bit for bit in OFF, PLY and OBJ, and simplify (levels,
# stop reasons, output vertices a bit-exact subset of the input's).
set -euo pipefail

if [[ $# -ne 4 ]]; then
  echo "usage: test_cli.sh DELAUNAY_MESH DM_SAME_VERTICES DATA_DIR WORK_DIR" >&2
  exit 2
fi
tool=$(realpath "$1") same=$(realpath "$2") data=$(realpath "$3") work=$4
[[ -x $tool && -x $same && -f $data/elephant.off ]] || { echo "missing tool, helper or $data/elephant.off" >&2; exit 2; }
rm -rf "$work"
mkdir -p "$work"
cd "$work"

failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok:   $*"; }

# expect CODE DESCRIPTION -- COMMAND...: run COMMAND (stdout in out.txt, stderr in err.txt) and
# check its exit code.
expect() {
  local code=$1 what=$2
  shift 3
  local rc=0
  "$@" >out.txt 2>err.txt || rc=$?
  if [[ $rc -eq $code ]]; then pass "$what (exit $rc)"; else
    fail "$what: exit $rc, expected $code"; sed 's/^/      /' out.txt err.txt; fi
}
# expect_error CODE DESCRIPTION MESSAGE IN: `refine IN result.off` must fail with CODE, print
# MESSAGE on stderr, and leave no result.off (nor a temporary file) behind.
expect_error() {
  local code=$1 what=$2 message=$3 input=$4
  rm -f result.off
  expect "$code" "$what" -- "$tool" refine "$input" result.off
  grep -qi -- "$message" err.txt || fail "$what: stderr lacks '$message': $(cat err.txt)"
  [[ ! -e result.off ]] || fail "$what: result.off was written"
  ! ls result.off.partial-* >/dev/null 2>&1 || fail "$what: a temporary file was left behind"
}
contains() { grep -q -- "$2" "$1" || fail "$1 lacks '$2'"; }

# --- help and usage -----------------------------------------------------------------------------
for h in --help -h help; do
  expect 0 "delaunay_mesh $h" -- "$tool" "$h"
  contains out.txt "Exit codes"
  contains out.txt "delaunay_mesh simplify IN OUT --vertices N"
  contains out.txt "--levels N1,N2"
  contains out.txt "--construction edge-refinement|geodesic-voronoi|naive-sampling"
done
expect 1 "no command" -- "$tool"
expect 1 "unknown command" -- "$tool" frobnicate x.off
expect 1 "refine without OUT" -- "$tool" refine "$data/elephant.off"
expect 1 "unknown option" -- "$tool" refine "$data/elephant.off" x.off --colour red
expect 1 "bad --kernel" -- "$tool" refine "$data/elephant.off" x.off --kernel float
expect 1 "bad --rule" -- "$tool" refine "$data/elephant.off" x.off --rule=random
expect 1 "bad --max-splits" -- "$tool" refine "$data/elephant.off" x.off --max-splits -3
expect 1 "STL output" -- "$tool" refine "$data/elephant.off" x.stl
expect 1 "check with two files" -- "$tool" check a.off b.off
[[ ! -e x.off && ! -e x.stl ]] || fail "an output was written after a usage error"

# --- input errors -------------------------------------------------------------------------------
printf 'OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n' >quad.off
printf 'OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0.5 0\n3 1 4 2\n4 0 1 2 3\n' >mixed.off
printf 'OFF\n3 1 0\n0 0 0\nnan 0 0\n1 1 0\n3 0 1 2\n' >nan.off
printf 'v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n' >inf.obj
printf 'OFF\n4 2 0\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n3 0 1 3\n3 0 2 1\n' >zero_area.off
printf 'OFF\n4 2 0\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n3 0 1 3\n3 1 1 3\n' >repeated.off
printf 'OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n' >nm_edge.off
printf 'OFF\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 0\n0 -1 1\n3 0 1 2\n3 0 3 4\n' >nm_vertex.off
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n1 1 0\n3 0 1 9\n' >bad_index.off
printf 'OFF\n3 0 0\n0 0 0\n1 0 0\n1 1 0\n' >no_face.off
printf 'this is not a mesh\n' >garbage.off

expect_error 2 "missing file" "cannot open" does_not_exist.off
expect_error 2 "unsupported extension" "unsupported format" "$data/../meshes/elephant.off.gz"
expect_error 2 "quad face" "not a triangle mesh" quad.off
expect_error 2 "quad among triangles" "not a triangle mesh" mixed.off
expect_error 2 "quad mesh of the demo data" "not a triangle mesh" "$data/cube_quad.off"
expect_error 2 "NaN coordinate" "non-finite" nan.off
expect_error 2 "infinite coordinate (OBJ)" "non-finite" inf.obj
expect_error 2 "zero-area face" "zero-area face" zero_area.off
expect_error 2 "face with a repeated vertex" "zero-area face" repeated.off
expect_error 2 "non-manifold edge" "non-manifold" nm_edge.off
expect_error 2 "non-manifold vertex" "non-manifold" nm_vertex.off
expect_error 2 "face index out of range" "bad_index.off:6: face #0 uses vertex index 9 but the file has 3 vertices" bad_index.off
expect_error 2 "no face" "no face" no_face.off
expect_error 2 "garbage" "cannot parse" garbage.off
expect 2 "check of a quad mesh" -- "$tool" check quad.off
expect 2 "stats of a non-manifold mesh" -- "$tool" stats nm_edge.off

# Malformed files that crashed or exhausted CGAL 5.5.1's readers (fuzz/regressions/): an input
# error with a message, never a crash (139), an exception (3) or a huge allocation.
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3e9 0 1 2\n' >huge_facet.off
printf 'OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n-10 3 1 2\n' >negative_facet.off
printf 'OFF\n2000000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >huge_vertex_count.off
printf 'OFF\n3 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >huge_face_count.off
printf 'nOFF\n3\n-5 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >negative_vertex_count.off
printf 'ply\nformat ascii 1.0\nproperty double x\nelement vertex 0\nend_header\n' >property_first.ply
printf 'ply\nformat ascii 1.0\nelement vertex 4888888888\nend_header\n' >huge_count_no_property.ply
printf 'ply\nformat ascii 1.0\nelement vertex 4888888888\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n' >huge_vertex_count.ply
printf 'ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty double x\nproperty double y\nproperty double z\nend_header\n' >huge_binary_count.ply
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n' >huge_list.ply
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float96 z\nend_header\n' >unknown_type.ply
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty list uchar float x\nproperty float y\nproperty float z\nend_header\n' >list_x.ply
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n' >nan.ply
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n' >truncated.ply
expect_error 2 "OFF facet of 3e9 vertices" "huge_facet.off:6: face #0: '3e9' is not a number of vertices" huge_facet.off
expect_error 2 "OFF facet of -10 vertices" "negative_facet.off:8: face #1: '-10' is not a number of vertices" negative_facet.off
! grep -q "_M_default_append" err.txt || fail "OFF facet of -10 vertices: the library's message leaked out"
expect_error 2 "OFF header of 2e9 vertices" "declares 2000000000 vertices" huge_vertex_count.off
expect_error 2 "OFF header of 2e9 faces" "declares 2000000000 faces" huge_face_count.off
expect_error 2 "nOFF header of -5 vertices" "negative or huge number of vertices" negative_vertex_count.off
expect_error 2 "PLY property before any element" "'property' before any 'element'" property_first.ply
expect_error 2 "PLY element vertex 4888888888 without properties" "has no property x" huge_count_no_property.ply
expect_error 2 "PLY element vertex 4888888888" "declares 4888888888 items" huge_vertex_count.ply
expect_error 2 "binary PLY with 1000 vertices and no data" "declares 1000 items" huge_binary_count.ply
expect_error 2 "PLY face list of 4e9 indices" "declares 4000000000 values" huge_list.ply
expect_error 2 "PLY unknown property type" "expected 'property TYPE NAME'" unknown_type.ply
expect_error 2 "PLY coordinate that is a list" "is a list" list_x.ply
expect_error 2 "PLY NaN coordinate" "cannot read property z" nan.ply
expect_error 2 "PLY truncated face" "cannot read value #2" truncated.ply
for f in huge_facet.off negative_facet.off property_first.ply huge_count_no_property.ply; do
  expect 2 "check $f" -- "$tool" check "$f"
done

# The counts of the header are the file's contract: an element more or less, or content after the
# declared elements, is an input error naming the line (never a face dropped, a vertex isolated or
# a line ignored silently). Comments (#) and blank lines are fine anywhere in OFF.
off_square() { # off_square "V F" LINES...: the unit square's 4 vertices with the header "OFF\nV F 0"
  local counts=$1
  shift
  printf 'OFF\n%s 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n' "$counts"
  printf '%s\n' "$@"
}
off_square "4 1" "3 0 1 2" "3 1 3 2" >more_faces.off
off_square "4 2" "3 0 1 2" "3 1 3 2" "3 0 3 1" "3 0 2 3" >two_more_faces.off
off_square "4 3" "3 0 1 2" "3 1 3 2" >fewer_faces.off
off_square "4 2" "3 0 1 2" "3 1 3 2" "this is not a face" >trailing.off
off_square "4 2" "3 0 1 2" "3 1 3 2" "end" "# a comment" >trailing_word.off
off_square "4 2" "3 0 1 2" "3 1 3 2" "" "# comments and blank lines after the elements" "" "  # are fine" "" >trailing_comments.off
off_square "4 2" "# a comment between faces" "3 0 1 2  # and after one" "" "3 1 3 2" >inner_comments.off
printf 'OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 3 2\n' >more_vertices.off
printf 'OFF\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 3 2\n' >fewer_vertices.off
off_square "4 2" "3 0 1 2" "3 1 12 2" >index_12.off
off_square "4 2" "3 0 1 2" "3 1 3 2 5 6" >face_extra_value.off
off_square "4 2" "3 0 1 2 7" "3 1 3 2 0.5 0.5 0.5  # a colour-map index, RGB" >face_colours.off
off_square "4 1" "3 0 1 2 255 0 0 255" "3 1 3 2 # RGBA, none" >face_colours_more.off
off_square "4 2" "3 0 1 2" "3 1 x 2" >face_bad_index.off
off_square "4 2" "3 0 1 2" "3 1 3" >face_short.off
expect_error 2 "OFF: one face more than the header declares" "more_faces.off:8: 1 more face than the header's 1" more_faces.off
expect_error 2 "OFF: two faces more than the header declares" "two_more_faces.off:9: 2 more faces than the header's 2" two_more_faces.off
expect_error 2 "OFF: one face fewer than the header declares" "fewer_faces.off:8: .*1 face fewer than the header's 3" fewer_faces.off
expect_error 2 "OFF: one vertex more than the header declares" "more_vertices.off:6: 1 more vertex than the header's 3" more_vertices.off
expect_error 2 "OFF: one vertex fewer than the header declares" "fewer_vertices.off:7: 1 vertex fewer than the header's 5" fewer_vertices.off
expect_error 2 "OFF: trailing content" "trailing.off:9: trailing content after the declared elements" trailing.off
expect_error 2 "OFF: a trailing word" "trailing_word.off:9: trailing content after the declared elements" trailing_word.off
expect 0 "OFF: comments and blank lines after the elements are fine" -- "$tool" refine trailing_comments.off trailing_comments_dm.off
expect 0 "OFF: comments and blank lines between the elements are fine" -- "$tool" refine inner_comments.off inner_comments_dm.off
cmp -s trailing_comments_dm.off inner_comments_dm.off || fail "the comments changed the mesh read"
expect_error 2 "OFF: index out of range, named" "index_12.off:8: face #1 uses vertex index 12 but the file has 4 vertices" index_12.off
expect_error 2 "OFF: a value after the indices that is not a colour" "face_extra_value.off:8: face #1: 2 values after its 3 vertex indices" face_extra_value.off
expect 0 "OFF: face colours are fine" -- "$tool" refine face_colours.off face_colours_dm.off
cmp -s face_colours_dm.off trailing_comments_dm.off || fail "face_colours.off does not read as the square"
expect_error 2 "OFF: a face more than declared, after a coloured one" "face_colours_more.off:8: 1 more face than the header's 1" face_colours_more.off
expect_error 2 "OFF: a face index that is not a number" "face_bad_index.off:8: face #1: 'x' is not a vertex index" face_bad_index.off
expect_error 2 "OFF: a face with too few indices" "face_short.off:8: face #1 declares 3 vertices but lists 2" face_short.off
for f in more_faces.off fewer_faces.off more_vertices.off trailing.off index_12.off; do
  expect 2 "check $f" -- "$tool" check "$f"
  expect 2 "stats $f" -- "$tool" stats "$f"
done

# OBJ: no counts, but every line is a statement; indices are 1-based, negative ones relative to
# the vertices defined so far (OBJ specification).
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n' >square.obj
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf -4 -3 -2\nf -3 -1 -2\n' >square_relative.obj
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 1 1 0\nf 2/7/1 -1/8/2 3//3\n' >square_mixed.obj
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 9 3\n' >index_9.obj
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 5 3\n' >index_5.obj
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 0 1 2\n' >index_0.obj
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\nv 1 1 0\n' >relative_out.obj
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3 x\n' >obj_bad_index.obj
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\nthis is not OBJ\n' >obj_garbage.obj
expect 0 "OBJ: refine the square" -- "$tool" refine square.obj square_obj.off
expect 0 "OBJ: relative (negative) indices" -- "$tool" refine square_relative.obj square_relative.off
cmp -s square_obj.off square_relative.off || fail "relative OBJ indices do not read as the absolute ones"
expect 0 "OBJ: relative indices between vertices, with texture and normal indices" -- "$tool" refine square_mixed.obj square_mixed.off
cmp -s square_obj.off square_mixed.off || fail "square_mixed.obj does not read as square.obj"
expect_error 2 "OBJ: index out of range, named" "index_9.obj:6: face #1 uses vertex index 9 but the file has 4 vertices" index_9.obj
expect_error 2 "OBJ: index one past the end" "index_5.obj:6: face #1 uses vertex index 5 but the file has 4 vertices" index_5.obj
expect_error 2 "OBJ: index 0" "index_0.obj:5: face #0 uses vertex index 0 (OBJ indices start at 1" index_0.obj
expect_error 2 "OBJ: relative index before the first vertex" "relative_out.obj:4: face #0 uses vertex index -4 but only 3 vertices precede it" relative_out.obj
expect_error 2 "OBJ: a face index that is not a number" "obj_bad_index.obj:6: face #1: 'x' is not a vertex index" obj_bad_index.obj
expect_error 2 "OBJ: a line that is not a statement" "obj_garbage.obj:7: unknown OBJ statement 'this'" obj_garbage.obj

# ASCII PLY: data after the declared elements (here a second face the header does not count).
ply_head='ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\nproperty double z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n'
printf "${ply_head}"'0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 3 2\n' >more_faces.ply
printf "${ply_head}"'0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n\n  \n' >trailing_blank.ply
printf "${ply_head}"'0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 9\n' >index_9.ply
expect_error 2 "PLY: data after the declared elements" "more_faces.ply:15: trailing content after the declared elements" more_faces.ply
expect 0 "PLY: trailing blank lines are fine" -- "$tool" stats trailing_blank.ply
expect_error 2 "PLY: index out of range, named" "index_9.ply:14: face #0 uses vertex index 9 but the file has 4 vertices" index_9.ply

# A Möbius strip is a manifold but has no consistent orientation: said so, not "non-manifold".
awk 'BEGIN {
  n = 5; pi = atan2(0, -1); print "OFF"; print 2 * n, 2 * n, 0
  for(i = 0; i < n; ++i) { a = 2 * pi * i / n
    for(s = -1; s <= 1; s += 2) { w = 0.3 * s; r = 1 + w * cos(a / 2)
      printf "%.6f %.6f %.6f\n", r * cos(a), r * sin(a), w * sin(a / 2) } }
  for(i = 0; i < n; ++i) { a0 = 2 * i; b0 = a0 + 1
    if(i + 1 < n) { a1 = a0 + 2; b1 = a0 + 3 } else { a1 = 1; b1 = 0 } # the half twist
    print 3, a0, a1, b0; print 3, b0, a1, b1 } }' >mobius.off
expect_error 2 "Möbius strip" "non-orientable surface (e.g. a Möbius strip)" mobius.off
! grep -q "non-manifold" err.txt || fail "a Möbius strip is reported as non-manifold: $(cat err.txt)"
expect 2 "check of a Möbius strip" -- "$tool" check mobius.off
contains err.txt "non-orientable surface"
expect 2 "stats of a Möbius strip" -- "$tool" stats mobius.off
contains err.txt "non-orientable surface"

# PLY with integer vertex coordinates (legal; CGAL 5.5.1 crashed on them): read exactly, ASCII and
# binary, as the same tetrahedron in OFF.
printf 'OFF\n4 4 0\n0 0 0\n3 0 0\n0 -2 0\n0 0 7\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' >tet_int.off
printf 'ply\nformat ascii 1.0\ncomment integer coordinates\nelement vertex 4\nproperty int x\nproperty short y\nproperty uchar z\nelement face 4\nproperty list uchar uint vertex_indices\nend_header\n0 0 0\n3 0 0\n0 -2 0\n0 0 7\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' >tet_int.ply
{
  printf 'ply\nformat binary_big_endian 1.0\nelement vertex 4\nproperty int32 x\nproperty int16 y\nproperty uint8 z\nelement face 4\nproperty list uchar ushort vertex_indices\nend_header\n'
  printf '\x00\x00\x00\x00\x00\x00\x00''\x00\x00\x00\x03\x00\x00\x00''\x00\x00\x00\x00\xff\xfe\x00''\x00\x00\x00\x00\x00\x00\x07'
  printf '\x03\x00\x00\x00\x02\x00\x01''\x03\x00\x00\x00\x01\x00\x03''\x03\x00\x00\x00\x03\x00\x02''\x03\x00\x01\x00\x02\x00\x03'
} >tet_int_be.ply
expect 0 "refine the OFF tetrahedron" -- "$tool" refine tet_int.off tet_int_dm.off
for f in tet_int.ply tet_int_be.ply; do
  expect 0 "refine $f (integer coordinates)" -- "$tool" refine "$f" "${f%.ply}_dm.off"
  cmp -s tet_int_dm.off "${f%.ply}_dm.off" || fail "$f does not read as tet_int.off"
  expect 0 "check $f" -- "$tool" check "$f"
done

# An existing OUT is left untouched by a failed run.
echo keep >kept.off
expect 2 "failed run over an existing OUT" -- "$tool" refine quad.off kept.off
[[ $(cat kept.off) == keep ]] || fail "kept.off was overwritten by a failed run"

# --- processing and output errors ---------------------------------------------------------------
expect 3 "--max-splits 2 on elephant.off" -- "$tool" refine "$data/elephant.off" capped.off --max-splits 2 --stats capped.json
contains err.txt "cap of 2 splits"
[[ ! -e capped.off && ! -e capped.json ]] || fail "an output was written after a processing error"
expect 4 "unwritable OUT" -- "$tool" refine "$data/elephant.off" no_such_dir/out.off
contains err.txt "cannot write"

# All or nothing: OUT, FILE.json, FILE.ply (and simplify's level files) are written to temporary
# files next to them and renamed into place only once every one is written. If any cannot be
# written: exit code 4, a message naming it, no output created, existing files left byte for byte.
# no_outputs WHAT FILES...: none of FILES exists, nor a temporary file of the tool anywhere here.
no_outputs() {
  local what=$1 f
  shift
  for f in "$@"; do
    [[ ! -e $f ]] || fail "$what: $f was written"
  done
  ! find . -name '*.partial-*' | grep -q . || fail "$what: a temporary file was left: $(find . -name '*.partial-*')"
}
# unchanged WHAT FILE: FILE is still byte-identical to FILE.before.
unchanged() { cmp -s "$2" "$2.before" || fail "$1: the existing $2 was changed"; }
# expect_output_error WHAT FILE_NAMED -- COMMAND...: exit code 4 and FILE_NAMED in the message.
expect_output_error() {
  local what=$1 named=$2
  shift 3
  expect 4 "$what" -- "$@"
  grep -qF -- "$named" err.txt || fail "$what: the message does not name $named: $(cat err.txt)"
}
printf 'an existing OUT\n' >kept_out.off && cp kept_out.off kept_out.off.before
printf '{"an existing": "stats file"}\n' >kept.json && cp kept.json kept.json.before
mkdir -p a_dir.ply a_dir.off
expect_output_error "refine --stats into a missing directory" "no_such_dir/x.json" -- \
  "$tool" refine tet_int.off kept_out.off --stats no_such_dir/x.json
unchanged "refine --stats into a missing directory" kept_out.off
no_outputs "refine --stats into a missing directory" no_such_dir
expect_output_error "refine --stats into a missing directory, new OUT and --colored-ply" "no_such_dir/x.json" -- \
  "$tool" refine tet_int.off new_out.off --stats no_such_dir/x.json --colored-ply new_out.ply
no_outputs "refine --stats into a missing directory, new OUT" new_out.off new_out.ply no_such_dir
expect_output_error "refine --colored-ply into a missing directory" "no_such_dir/c.ply" -- \
  "$tool" refine tet_int.off kept_out.off --colored-ply no_such_dir/c.ply --stats kept.json
unchanged "refine --colored-ply into a missing directory" kept_out.off
unchanged "refine --colored-ply into a missing directory" kept.json
expect_output_error "refine --colored-ply onto a directory" "a_dir.ply" -- \
  "$tool" refine tet_int.off kept_out.off --colored-ply a_dir.ply --stats new_stats.json
unchanged "refine --colored-ply onto a directory" kept_out.off
no_outputs "refine --colored-ply onto a directory" new_stats.json
[[ -d a_dir.ply && -z $(ls -A a_dir.ply) ]] || fail "refine --colored-ply onto a directory: a_dir.ply was changed"
expect_output_error "refine to an OUT in a missing directory, with --stats and --colored-ply" "no_such_dir/out.off" -- \
  "$tool" refine tet_int.off no_such_dir/out.off --stats new_stats.json --colored-ply new_c.ply
no_outputs "refine to an OUT in a missing directory" new_stats.json new_c.ply no_such_dir
expect_output_error "refine to an OUT that is a directory" "a_dir.off" -- \
  "$tool" refine tet_int.off a_dir.off --stats kept.json --colored-ply new_c.ply
unchanged "refine to an OUT that is a directory" kept.json
no_outputs "refine to an OUT that is a directory" new_c.ply
[[ -d a_dir.off && -z $(ls -A a_dir.off) ]] || fail "refine to an OUT that is a directory: a_dir.off was changed"
expect_output_error "refine --stats onto a device (never replaced)" "/dev/null" -- \
  "$tool" refine tet_int.off kept_out.off --stats /dev/null
unchanged "refine --stats onto a device" kept_out.off
[[ -c /dev/null ]] || fail "/dev/null is no longer a device"
expect_output_error "check --colored-ply into a missing directory" "no_such_dir/c.ply" -- \
  "$tool" check tet_int.off --colored-ply no_such_dir/c.ply
no_outputs "check --colored-ply into a missing directory" no_such_dir
if [[ $(id -u) -ne 0 ]]; then # permissions do not stop root
  mkdir -p read_only && chmod 555 read_only
  expect_output_error "refine --stats into a read-only directory" "read_only/x.json" -- \
    "$tool" refine tet_int.off kept_out.off --stats read_only/x.json
  unchanged "refine --stats into a read-only directory" kept_out.off
  no_outputs "refine --stats into a read-only directory" read_only/x.json
  chmod 755 read_only
fi
# A failure after the work (the checks before it pass): a FILE.json whose name is too long for its
# temporary file (NAME_MAX is 255), which is made after OUT's.
long_name=$(printf 'x%.0s' $(seq 245)).json
expect_output_error "refine: --stats fails after the work" "$long_name" -- \
  "$tool" refine tet_int.off kept_out.off --stats "$long_name" --colored-ply new_c.ply
unchanged "refine: --stats fails after the work" kept_out.off
no_outputs "refine: --stats fails after the work" "$long_name" new_c.ply
expect_output_error "refine: --stats fails after the work, new OUT" "$long_name" -- \
  "$tool" refine tet_int.off new_out.off --stats "$long_name"
no_outputs "refine: --stats fails after the work, new OUT" new_out.off "$long_name"
expect 1 "refine: OUT and --stats the same file" -- "$tool" refine tet_int.off same.off --stats ./same.off
contains err.txt "same file"
no_outputs "refine: OUT and --stats the same file" same.off
expect 0 "refine with --stats and --colored-ply over existing files" -- \
  "$tool" refine tet_int.off kept_out.off --stats kept.json --colored-ply kept_out.ply
cmp -s kept_out.off tet_int_dm.off || fail "the existing OUT was not replaced by the refined mesh"
contains kept.json '"nld_after": 0'
[[ -s kept_out.ply ]] || fail "kept_out.ply was not written"
no_outputs "refine with --stats and --colored-ply over existing files"

# --- refine, then check -------------------------------------------------------------------------
for mesh in elephant elephant-with-holes; do
  expect 5 "check $mesh.off (not a Delaunay mesh)" -- "$tool" check "$data/$mesh.off"
  contains out.txt "not a Delaunay mesh"
  expect 0 "refine $mesh.off" -- "$tool" refine "$data/$mesh.off" "$mesh.off" --stats "$mesh.json"
  contains out.txt "^refined .*$mesh.off: .* V -> .* V, .* split.* 0 NLD left"
  [[ ! -s err.txt ]] || fail "refine $mesh.off wrote to stderr (not a terminal): $(cat err.txt)"
  contains "$mesh.json" '"nld_after": 0'
  contains "$mesh.json" '"splits": '
  expect 0 "check refined $mesh.off" -- "$tool" check "$mesh.off"
  contains out.txt "Delaunay mesh (all"
  expect 0 "input vertices of $mesh.off bit-exact in the output" -- "$same" "$data/$mesh.off" "$mesh.off"
  expect 0 "stats of refined $mesh.off" -- "$tool" stats "$mesh.off"
  contains out.txt "Delaunay mesh:     yes"
done
expect 0 "stats elephant-with-holes.off" -- "$tool" stats "$data/elephant-with-holes.off"
contains out.txt "boundary cycles:"
contains out.txt "components:        1"

# The adaptive rule's last resort runs under the tool's visitor (it declares on_restart()): on
# pinion, a CAD mesh, the first run cascades and is undone, and the result is no larger than Dyer's
# rule's. The vertices of the undone runs are not written: the output has the input's vertices and
# one per split, none isolated.
for kernel in epick epeck; do
  expect 0 "refine pinion.off --kernel $kernel (the last resort)" -- \
    "$tool" refine "$data/pinion.off" "pinion_$kernel.off" --kernel "$kernel" --stats "pinion_$kernel.json"
  adaptive=$(sed -n 's/^ *"splits": \([0-9]*\).*/\1/p' "pinion_$kernel.json")
  expect 0 "refine pinion.off --kernel $kernel --rule dyer" -- \
    "$tool" refine "$data/pinion.off" "pinion_dyer.off" --kernel "$kernel" --rule dyer --stats pinion_dyer.json
  dyer=$(sed -n 's/^ *"splits": \([0-9]*\).*/\1/p' pinion_dyer.json)
  [[ -n $adaptive && -n $dyer && $adaptive -le $dyer ]] ||
    fail "pinion --kernel $kernel: $adaptive splits with the default rule, more than Dyer's $dyer"
  expect 0 "  pinion_$kernel.off is a Delaunay mesh" -- "$tool" check "pinion_$kernel.off"
  expect 0 "  its input vertices are bit-exact" -- "$same" "$data/pinion.off" "pinion_$kernel.off"
  expect 0 "  stats" -- "$tool" stats "pinion_$kernel.off"
  contains out.txt "vertices:          $((650 + adaptive)) (0 isolated)"
done

# Isolated vertices (used by no face) are not part of the surface: kept, at their place in the file.
printf 'OFF\n5 1 0\n0 0 0\n0.1 0.2 0.3\n2 0 0\n1 0.25 0\n-7 8 9\n3 0 2 3\n' >isolated.off
expect 0 "refine a mesh with isolated vertices" -- "$tool" refine isolated.off isolated_dm.off
expect 0 "  its vertices (isolated ones included) keep their place" -- "$same" isolated.off isolated_dm.off
expect 0 "  it is a Delaunay mesh" -- "$tool" check isolated_dm.off
expect 0 "  stats" -- "$tool" stats isolated.off
contains out.txt "vertices:          5 (2 isolated)"
expect 0 "refine cube-ouvert.off (an isolated vertex)" -- "$tool" refine "$data/cube-ouvert.off" cube-ouvert.off
expect 0 "  its vertices keep their place" -- "$same" "$data/cube-ouvert.off" cube-ouvert.off

# --- every option, and the other formats --------------------------------------------------------
for kernel in epick epeck; do
  for rule in geometry dyer; do
    for order in stack queue; do
      name="el_${kernel}_${rule}_${order}.off"
      expect 0 "refine --kernel $kernel --rule $rule --order $order" -- \
        "$tool" refine "$data/elephant.off" "$name" --kernel "$kernel" --rule "$rule" --order "$order"
      expect 0 "  its input vertices are bit-exact" -- "$same" "$data/elephant.off" "$name"
      if [[ $kernel == epick ]]; then
        expect 0 "  it is a Delaunay mesh" -- "$tool" check "$name"
      fi
    done
  done
done

# --construction: the three constructions of Liu et al. 2015 on a small mesh with boundary, both kernels.
for construction in edge-refinement geodesic-voronoi naive-sampling; do
  for kernel in epick epeck; do
    name="blob_${construction}_${kernel}.off"
    expect 0 "refine --construction $construction --kernel $kernel" -- \
      "$tool" refine "$data/blob.off" "$name" --construction "$construction" --kernel "$kernel" --stats "${name%.off}.json"
    contains out.txt "^refined .*blob.off: 138 V -> .* V, .* 0 NLD left"
    contains "${name%.off}.json" "\"construction\": \"$construction\""
    if [[ $construction != edge-refinement ]]; then
      contains out.txt "$construction: .* samples of .* candidates, 0 repair splits, Voronoi cells outside their 1-ring: 0"
    fi
    expect 0 "  it is a Delaunay mesh" -- "$tool" check "$name"
    expect 0 "  its input vertices are bit-exact" -- "$same" "$data/blob.off" "$name"
  done
done
expect 0 "refine blob.off without --construction" -- "$tool" refine "$data/blob.off" blob_default.off
cmp -s blob_default.off blob_edge-refinement_epick.off || fail "--construction edge-refinement is not the default"
expect 0 "refine --construction geodesic-voronoi with a boundary (elephant-with-holes)" -- \
  "$tool" refine "$data/elephant-with-holes.off" holes_voronoi.off --construction geodesic-voronoi
expect 0 "  it is a Delaunay mesh" -- "$tool" check holes_voronoi.off
expect 0 "  its input vertices are bit-exact" -- "$same" "$data/elephant-with-holes.off" holes_voronoi.off
expect 1 "bad --construction" -- "$tool" refine "$data/blob.off" x.off --construction voronoi
contains err.txt "construction must be edge-refinement, geodesic-voronoi or naive-sampling"
expect 1 "--rule with --construction geodesic-voronoi" -- "$tool" refine "$data/blob.off" x.off --construction geodesic-voronoi --rule dyer
expect 3 "--construction naive-sampling over --max-splits" -- "$tool" refine "$data/blob.off" x.off --construction naive-sampling --max-splits 100
[[ ! -e x.off ]] || fail "an output was written after a --construction error"

# Through PLY and OBJ, every coordinate of the refined mesh (inserted ones too) survives: refining
# an already Delaunay mesh changes nothing, so reading it back must give the OFF output exactly.
for ext in ply obj; do
  expect 0 "refine elephant.off to .$ext" -- "$tool" refine "$data/elephant.off" "elephant.$ext"
  expect 0 "check elephant.$ext" -- "$tool" check "elephant.$ext"
  expect 0 "elephant.$ext back to OFF" -- "$tool" refine "elephant.$ext" "from_$ext.off"
  contains out.txt " 0 splits"
  expect 0 "all vertices bit-exact through .$ext" -- "$same" elephant.off "from_$ext.off"
  expect 0 "  and no vertex added" -- "$same" "from_$ext.off" elephant.off
done

# STL input (ASCII; CGAL merges the repeated corners): a tetrahedron.
facet() {
  printf ' facet normal 0 0 0\n  outer loop\n   vertex %s\n   vertex %s\n   vertex %s\n  endloop\n endfacet\n' "$@"
}
{
  echo "solid tet"
  facet "0 0 0" "0 1 0" "1 0 0"
  facet "0 0 0" "1 0 0" "0 0 1"
  facet "0 0 0" "0 0 1" "0 1 0"
  facet "1 0 0" "0 1 0" "0 0 1"
  echo "endsolid tet"
} >tet.stl
expect 0 "refine an STL tetrahedron" -- "$tool" refine tet.stl tet.off
expect 0 "check it" -- "$tool" check tet.off
expect 0 "stats of it" -- "$tool" stats tet.off
contains out.txt "faces:             4"
contains out.txt "vertices:          4 (0 isolated)"

# --- simplify -----------------------------------------------------------------------------------
off_vertices() { sed -n 2p "$1" | awk '{print $1}'; } # the vertex count of an OFF file written by the tool

# Usage and input errors: exit code, message, no output (neither OUT nor a level file).
expect_simplify_error() {
  local code=$1 what=$2 message=$3
  shift 3
  rm -f simp.off simp_*.off simp.json
  expect "$code" "$what" -- "$tool" simplify "$@"
  grep -qi -- "$message" err.txt || fail "$what: stderr lacks '$message': $(cat err.txt)"
  ! ls simp.off simp_*.off simp.json simp*.partial-* >/dev/null 2>&1 || fail "$what: an output was written"
}
expect_simplify_error 1 "simplify --vertices 3" "at least 4 vertices" elephant.off simp.off --vertices 3
expect_simplify_error 1 "simplify --vertices above V" "more than the 2793 vertices" elephant.off simp.off --vertices 2794 --levels 3000
expect_simplify_error 1 "simplify --vertices 0" "at least 4 vertices" elephant.off simp.off --vertices 0
expect_simplify_error 1 "simplify without --vertices" "needs --vertices" elephant.off simp.off
expect_simplify_error 1 "simplify --vertices abc" "vertex count" elephant.off simp.off --vertices abc
expect_simplify_error 1 "simplify --vertices -5" "vertex count" elephant.off simp.off --vertices -5
expect_simplify_error 1 "simplify, a level above V" "level 5000 of --levels is more than" elephant.off simp.off --vertices 500 --levels 1000,5000
expect_simplify_error 1 "simplify, a level below N" "below --vertices" elephant.off simp.off --vertices 500 --levels 1000,400
expect_simplify_error 1 "simplify, a bad level" "vertex count" elephant.off simp.off --vertices 500 --levels 1000,,800
expect_simplify_error 1 "simplify --max-error -1" "non-negative number" elephant.off simp.off --vertices 500 --max-error -1
expect_simplify_error 1 "simplify --kernel float" "--kernel must be" elephant.off simp.off --vertices 500 --kernel float
expect_simplify_error 1 "simplify --placement middle" "--placement must be" elephant.off simp.off --vertices 500 --placement middle
expect_simplify_error 1 "simplify to STL" "must end in" elephant.off simp.stl --vertices 500
expect_simplify_error 1 "simplify without OUT" "input and an output" elephant.off --vertices 500
expect_simplify_error 2 "simplify a quad mesh" "not a triangle mesh" quad.off simp.off --vertices 4
expect_simplify_error 2 "simplify a non-manifold mesh" "non-manifold" nm_edge.off simp.off --vertices 4
expect_simplify_error 2 "simplify a missing file" "cannot open" does_not_exist.off simp.off --vertices 4
expect 4 "simplify to an unwritable OUT" -- "$tool" simplify elephant.off no_such_dir/simp.off --vertices 500
contains err.txt "no_such_dir/simp.off"

# IN is not a Delaunay mesh: refined first (as `refine` does, so elephant.off of the refine
# section above is that refined mesh), said on stdout.
expect 0 "simplify $data/elephant.off (not a Delaunay mesh)" -- \
  "$tool" simplify "$data/elephant.off" el_500.off --vertices 500 --stats el_500.json
contains out.txt "elephant.off is not a Delaunay mesh: refined first (18 splits"
contains out.txt "^simplified .*: 2793 V -> 500 V, .* type-I removal.*type-II removal.*target reached"
[[ ! -s err.txt ]] || fail "simplify wrote to stderr (not a terminal): $(cat err.txt)"
[[ $(off_vertices el_500.off) == 500 ]] || fail "el_500.off has $(off_vertices el_500.off) vertices, not 500"
contains el_500.json '"stop": "target reached"'
contains el_500.json '"output_vertices": 500'
expect 0 "  the result is a Delaunay mesh" -- "$tool" check el_500.off
expect 0 "  its vertices are vertices of the refined mesh, bit for bit, in order" -- "$same" --subset elephant.off el_500.off
expect 1 "  (and the subset check can fail)" -- "$same" --subset el_500.off elephant.off

# IN is a Delaunay mesh (the refined one): no refinement; levels written next to OUT.
expect 0 "simplify the refined elephant with --levels" -- \
  "$tool" simplify elephant.off el_s.off --vertices 300 --levels 2000,1000,500,300
! grep -q "refined first" out.txt || fail "a Delaunay mesh was refined first"
contains out.txt "2793 V -> 300 V, .* target reached, .* -> el_s.off (+ 4 level files)"
for n in 2000 1000 500 300; do
  [[ -f el_s_$n.off ]] || { fail "el_s_$n.off was not written"; continue; }
  [[ $(off_vertices el_s_$n.off) == "$n" ]] || fail "el_s_$n.off has $(off_vertices el_s_$n.off) vertices, not $n"
  expect 0 "  level $n is a Delaunay mesh" -- "$tool" check el_s_$n.off
  expect 0 "  level $n: its vertices are input vertices, bit for bit" -- "$same" --subset elephant.off el_s_$n.off
done
cmp -s el_s.off el_s_300.off || fail "el_s.off differs from its last level el_s_300.off"
cmp -s el_s_500.off el_500.off || fail "the 500-vertex level differs from a direct simplification to 500"
expect 0 "  OUT is a Delaunay mesh" -- "$tool" check el_s.off

# --placement optimal: the levels and OUT are Delaunay meshes, some vertices moved (so they are no
# longer a subset of the input's).
expect 0 "simplify the refined elephant with --placement optimal" -- \
  "$tool" simplify elephant.off el_o.off --vertices 300 --levels 1000 --placement optimal
contains out.txt "2793 V -> 300 V, [0-9]* type-I removals ([1-9][0-9]* moved), .* target reached"
for f in el_o.off el_o_1000.off; do
  expect 0 "  $f is a Delaunay mesh" -- "$tool" check $f
done
expect 1 "  its vertices are not all input vertices (some moved)" -- "$same" --subset elephant.off el_o.off

# --route collapse-refine (simplify_to_delaunay_mesh()): straight from the raw input, which is not a
# Delaunay mesh; OUT is one with exactly N vertices, written with new points.
expect 0 "simplify the raw elephant with --route collapse-refine" -- \
  "$tool" simplify "$data/elephant.off" el_c.off --vertices 300 --route collapse-refine --stats el_c.json
contains out.txt "2775 V -> 300 V, [1-9][0-9]* collapsed, [0-9]* splits by the refinement, .* target reached"
[[ $(off_vertices el_c.off) == "300" ]] || fail "el_c.off has $(off_vertices el_c.off) vertices, not 300"
expect 0 "  el_c.off is a Delaunay mesh" -- "$tool" check el_c.off
contains el_c.json '"route": "collapse-refine"'
contains el_c.json '"output_vertices": 300'
expect 0 "  the same with --kernel epeck" -- \
  "$tool" simplify "$data/elephant.off" el_ce.off --vertices 300 --route collapse-refine --kernel epeck
expect 0 "  el_ce.off is a Delaunay mesh" -- "$tool" check el_ce.off
expect 1 "  --route collapse-refine with --levels" -- \
  "$tool" simplify "$data/elephant.off" x.off --vertices 300 --levels 500 --route collapse-refine
expect 1 "  --route collapse-refine with --max-error" -- \
  "$tool" simplify "$data/elephant.off" x.off --vertices 300 --max-error 1 --route collapse-refine
expect 1 "  a bad --route" -- "$tool" simplify "$data/elephant.off" x.off --vertices 300 --route gh
expect 1 "  --route collapse-refine above the input's vertex count" -- \
  "$tool" simplify "$data/elephant.off" x.off --vertices 3000 --route collapse-refine
[[ ! -e x.off ]] || fail "x.off was written by a refused --route collapse-refine"

# The target cannot be reached: the mesh where it stopped is written, the reason is on stderr, exit 0.
expect 0 "simplify to 4 vertices (not reachable)" -- "$tool" simplify el_500.off el_min.off --vertices 4 --levels 20
contains err.txt "stopped at [0-9]* vertices: no removable vertex left; target was 4; levels not written: 20"
contains out.txt "no removable vertex left"
expect 0 "  the result is a Delaunay mesh" -- "$tool" check el_min.off
[[ ! -e el_min_20.off ]] || fail "el_min_20.off was written though the simplification stopped above 20"
expect 0 "simplify with --max-error 0" -- "$tool" simplify el_500.off el_e0.off --vertices 100 --max-error 0 --stats el_e0.json
contains err.txt "stopped at [0-9]* vertices: error bound reached (--max-error); target was 100"
contains el_e0.json '"stop": "error bound reached"'
expect 0 "  the result is a Delaunay mesh" -- "$tool" check el_e0.off
expect 0 "simplify a tetrahedron to its 4 vertices" -- "$tool" simplify tet.stl tet_s.off --vertices 4
contains out.txt "4 V -> 4 V, 0 type-I removals, 0 type-II removals"

# simplify writes OUT, its level files and FILE.json all or nothing, too.
printf 'an existing OUT\n' >kept_s.off && cp kept_s.off kept_s.off.before
mkdir -p kept_s_300.off # a level file that cannot be written: a directory has its name
expect_output_error "simplify, a level file that cannot be written" "kept_s_300.off" -- \
  "$tool" simplify el_500.off kept_s.off --vertices 200 --levels 400,300 --stats new_s.json
unchanged "simplify, a level file that cannot be written" kept_s.off
no_outputs "simplify, a level file that cannot be written" kept_s_400.off new_s.json
[[ -d kept_s_300.off && -z $(ls -A kept_s_300.off) ]] || fail "simplify: the directory kept_s_300.off was changed"
expect_output_error "simplify --stats into a missing directory" "no_such_dir/s.json" -- \
  "$tool" simplify el_500.off kept_s.off --vertices 200 --levels 400 --stats no_such_dir/s.json
unchanged "simplify --stats into a missing directory" kept_s.off
no_outputs "simplify --stats into a missing directory" kept_s_400.off no_such_dir
expect_output_error "simplify to an OUT in a missing directory" "no_such_dir/s.off" -- \
  "$tool" simplify el_500.off no_such_dir/s.off --vertices 200 --levels 400 --stats new_s.json
no_outputs "simplify to an OUT in a missing directory" new_s.json no_such_dir
expect 1 "simplify: a level file and --stats the same file" -- \
  "$tool" simplify el_500.off same.off --vertices 200 --levels 400 --stats same_400.off
contains err.txt "same file"
no_outputs "simplify: a level file and --stats the same file" same.off same_400.off
expect 0 "simplify over an existing OUT, with levels and --stats" -- \
  "$tool" simplify el_500.off kept_s.off --vertices 200 --levels 400 --stats kept_s.json
[[ $(off_vertices kept_s.off) == 200 && $(off_vertices kept_s_400.off) == 400 ]] || fail "simplify did not replace kept_s.off or write kept_s_400.off"
contains kept_s.json '"output_vertices": 200'
no_outputs "simplify over an existing OUT"

# The other kernel, formats, boundaries and isolated vertices.
expect 0 "simplify --kernel epeck" -- "$tool" simplify "$data/elephant.off" el_epeck_500.off --vertices 500 --kernel epeck
contains out.txt "refined first"
expect 0 "  the result is a Delaunay mesh" -- "$tool" check el_epeck_500.off
expect 0 "refine --kernel epeck with the default rule and order" -- "$tool" refine "$data/elephant.off" el_epeck_default.off --kernel epeck
expect 0 "  its vertices are those of refine --kernel epeck, bit for bit" -- \
  "$same" --subset el_epeck_default.off el_epeck_500.off
expect 0 "simplify the refined elephant with --kernel epeck" -- "$tool" simplify elephant.off el_epeck_s.off --vertices 500 --kernel epeck
cmp -s el_epeck_s.off el_500.off || fail "epeck and epick simplifications of the same Delaunay mesh differ"
expect 0 "simplify to PLY with levels" -- "$tool" simplify elephant.off el_s.ply --vertices 500 --levels 1000
expect 0 "  check el_s.ply" -- "$tool" check el_s.ply
expect 0 "  check el_s_1000.ply" -- "$tool" check el_s_1000.ply
expect 0 "simplify elephant-with-holes.off (boundary)" -- "$tool" simplify "$data/elephant-with-holes.off" holes_s.off --vertices 600
expect 0 "  check it" -- "$tool" check holes_s.off
expect 0 "  its vertices are those of the refined mesh" -- "$same" --subset elephant-with-holes.off holes_s.off
expect 0 "  stats: its boundary cycles are kept" -- "$tool" stats holes_s.off
grep "boundary cycles" out.txt >holes_s.cycles
"$tool" stats elephant-with-holes.off | grep "boundary cycles" | cmp -s - holes_s.cycles ||
  fail "the boundary cycles changed: $(cat holes_s.cycles)"
expect 0 "simplify cube-ouvert.off (an isolated vertex, dropped)" -- "$tool" simplify "$data/cube-ouvert.off" cube_s.off --vertices 6
expect 0 "  stats" -- "$tool" stats cube_s.off
contains out.txt "(0 isolated)"
expect 0 "  check it" -- "$tool" check cube_s.off
expect 0 "  its vertices are input vertices" -- "$same" --subset cube-ouvert.off cube_s.off

# --- --colored-ply (pictures) -------------------------------------------------------------------
# ply_count FILE ELEMENT: the count of ELEMENT in the PLY header of FILE.
ply_count() { sed -n "/^element $2 /{s/^element $2 \([0-9]*\)$/\1/p;q}" "$1"; }
# ply_check FILE V F: a binary PLY of V vertices (3 floats, 3 uchar) and F triangles (count, 3 ints,
# 3 uchar), nothing more.
ply_check() {
  local file=$1 v=$2 f=$3 header
  [[ -f $file ]] || { fail "$file was not written"; return; }
  [[ $(ply_count "$file" vertex) == "$v" ]] || fail "$file: $(ply_count "$file" vertex) vertices, expected $v"
  [[ $(ply_count "$file" face) == "$f" ]] || fail "$file: $(ply_count "$file" face) faces, expected $f"
  grep -aq "^format binary_little_endian 1.0$" "$file" || fail "$file: not a binary little-endian PLY"
  [[ $(grep -ac "^property uchar red$" "$file") == 2 ]] || fail "$file: no vertex and face colours"
  header=$(grep -abo -m1 "end_header" "$file" | cut -d: -f1)
  [[ $(stat -c %s "$file") == $((header + 11 + 15 * v + 16 * f)) ]] || fail "$file: wrong size for $v vertices and $f faces"
}
rm -f c_*.ply c_*.off
expect 0 "refine --colored-ply" -- "$tool" refine "$data/elephant.off" c_el.off --colored-ply c_el.ply
contains out.txt "2775 V -> 2793 V"
ply_check c_el.ply 2793 5594
cmp -s c_el.off elephant.off || fail "--colored-ply changed OUT"
expect 5 "check --colored-ply on a mesh that is not a Delaunay mesh" -- "$tool" check "$data/elephant.off" --colored-ply c_in.ply
ply_check c_in.ply 2775 5558
expect 0 "check --colored-ply on its Delaunay mesh" -- "$tool" check c_el.off --colored-ply=c_dm.ply
ply_check c_dm.ply 2793 5594
expect 0 "refine --colored-ply with a boundary (elephant-with-holes)" -- \
  "$tool" refine "$data/elephant-with-holes.off" c_holes.off --colored-ply c_holes.ply --kernel epeck
"$tool" stats c_holes.off >stats.txt
ply_check c_holes.ply "$(sed -n 's/^vertices: *\([0-9]*\) .*/\1/p' stats.txt)" "$(sed -n 's/^faces: *\([0-9]*\)$/\1/p' stats.txt)"
# The colours: as many red vertices as splits (a vertex record is 12 bytes of floats, then RGB).
header=$(grep -abo -m1 "end_header" c_el.ply | cut -d: -f1)
red=$(od -An -v -tu1 -w15 -j $((header + 11)) -N $((15 * 2793)) c_el.ply | awk '$13 == 220 && $14 == 20 && $15 == 20' | wc -l)
[[ $red == 18 ]] && pass "refine --colored-ply: 18 red vertices for 18 splits" || fail "refine --colored-ply: $red red vertices, expected 18"
expect 1 "--colored-ply needs .ply" -- "$tool" refine "$data/elephant.off" c_x.off --colored-ply c_x.off
expect 1 "check --colored-ply needs .ply" -- "$tool" check "$data/elephant.off" --colored-ply c_x.obj
expect 1 "check: unknown option" -- "$tool" check "$data/elephant.off" --colour c_x.ply
expect 2 "refine --colored-ply of a bad input writes nothing" -- "$tool" refine quad.off c_x.off --colored-ply c_x.ply
expect 3 "refine --colored-ply that fails writes nothing" -- "$tool" refine "$data/elephant.off" c_x.off --colored-ply c_x.ply --max-splits 3
[[ ! -e c_x.ply && ! -e c_x.off && ! -e c_x.obj ]] || fail "a file was written after an error"

# --- --coplanar-angle (issue 10): a planar fan of 200 thin triangles, tilted so that its
# coordinates are rounded: nothing is exactly coplanar any more; within 0.01 degree, flips suffice.
awk 'BEGIN { n = 202; pi = atan2(0, -1); c = cos(0.7); s = sin(0.7);
  print "OFF"; print n, n - 2, 0;
  for (i = 0; i < n; ++i) { x = cos(2 * pi * i / n); y = sin(2 * pi * i / n); printf "%.17g %.17g %.17g\n", x, c * y, s * y }
  for (i = 1; i + 1 < n; ++i) print 3, 0, i, i + 1 }' >tilted_fan.off
expect 0 "--coplanar-angle 0.01 on a tilted fan" -- "$tool" refine tilted_fan.off fan_dm.off --coplanar-angle 0.01 --stats fan.json
contains out.txt "0 splits"
contains out.txt "faces within 0.01 degrees of coplanar"
contains fan.json "largest_surface_deviation"
expect 0 "the result is a Delaunay mesh" -- "$tool" check fan_dm.off
expect 1 "bad --coplanar-angle" -- "$tool" refine tilted_fan.off x.off --coplanar-angle 90
expect 1 "--coplanar-angle needs a number" -- "$tool" refine tilted_fan.off x.off --coplanar-angle small

# --- --right-angle-points (issue 9): rows of squashed triangles on a cylinder (12 points per
# circle, every other circle turned by half a step, tau 16): by default the split points of the
# chords move off them by a few ulps, one split per chord; off, none moves and the splits cascade.
awk 'BEGIN { pi = atan2(0, -1); n = 12; r = 60; h = sqrt(3) / 2 * (2 * pi / n) / 16;
  print "OFF"; print n * (r + 1), 2 * n * r, 0;
  for (j = 0; j <= r; ++j) for (i = 0; i < n; ++i) { u = 2 * pi * (i + 0.5 * (j % 2)) / n; printf "%.17g %.17g %.17g\n", cos(u), sin(u), h * j }
  for (j = 0; j < r; ++j) for (i = 0; i < n; ++i) { a = j * n + i; b = j * n + (i + 1) % n; c = a + n; d = b + n;
    if (j % 2 == 0) { print 3, a, b, c; print 3, b, d, c } else { print 3, a, b, d; print 3, a, d, c } } }' >squashed_rows.off
expect 0 "squashed rows, right-angle points on (default)" -- "$tool" refine squashed_rows.off rows_on.off --stats rows_on.json
contains out.txt "moved off the edge to keep right angles"
expect 0 "squashed rows, --right-angle-points off" -- "$tool" refine squashed_rows.off rows_off.off --right-angle-points off --stats rows_off.json
grep -q "moved off the edge" out.txt && fail "--right-angle-points off: a point was moved off its edge"
grep -q '"right_angle_splits": 0' rows_off.json || fail "--right-angle-points off: right_angle_splits is not 0"
on=$(sed -n 's/.*"splits": *\([0-9]*\).*/\1/p' rows_on.json | head -1)
off=$(sed -n 's/.*"splits": *\([0-9]*\).*/\1/p' rows_off.json | head -1)
[[ -n $on && -n $off && $off -gt $on ]] && pass "--right-angle-points off: $off splits, more than $on" ||
  fail "--right-angle-points off: $off splits, on: $on"
expect 0 "the result without moves is a Delaunay mesh" -- "$tool" check rows_off.off
expect 1 "bad --right-angle-points" -- "$tool" refine squashed_rows.off x.off --right-angle-points maybe

# --- --redundant-splits (issue 9): pig.off (a boundary, 468 vertices) has split vertices that the
# Delaunay mesh does not need; by default they go again, with keep they stay: the same runs, so
# the kept splits are the removed ones plus the others, and both outputs are Delaunay meshes with
# the input's vertices first, bit for bit.
expect 0 "pig, redundant splits removed (default)" -- "$tool" refine "$data/pig.off" pig_removed.off --stats pig_removed.json
contains out.txt "more made and removed again"
expect 0 "pig, --redundant-splits keep" -- "$tool" refine "$data/pig.off" pig_kept.off --redundant-splits keep --stats pig_kept.json
grep -q "removed again" out.txt && fail "--redundant-splits keep: vertices were removed"
grep -q '"removed_splits": 0' pig_kept.json || fail "--redundant-splits keep: removed_splits is not 0"
kept=$(sed -n 's/.*"splits": *\([0-9]*\).*/\1/p' pig_kept.json | head -1)
left=$(sed -n 's/.*"splits": *\([0-9]*\).*/\1/p' pig_removed.json | head -1)
gone=$(sed -n 's/.*"removed_splits": *\([0-9]*\).*/\1/p' pig_removed.json | head -1)
[[ -n $kept && -n $left && -n $gone && $gone -gt 0 && $((left + gone)) -eq $kept ]] &&
  pass "--redundant-splits: $left + $gone removed = $kept kept" ||
  fail "--redundant-splits: $left splits and $gone removed, $kept with keep"
v_removed=$(sed -n '2p' pig_removed.off | cut -d' ' -f1)
v_kept=$(sed -n '2p' pig_kept.off | cut -d' ' -f1)
[[ $((v_kept - v_removed)) -eq $gone ]] && pass "the file has $gone vertices fewer" ||
  fail "vertices written: $v_removed (removed), $v_kept (kept)"
expect 0 "the result with removals is a Delaunay mesh" -- "$tool" check pig_removed.off
expect 0 "its input vertices are the input's, first and bit for bit" -- "$same" "$data/pig.off" pig_removed.off
expect 0 "the removal with --kernel epeck" -- "$tool" refine "$data/pig.off" pig_epeck.off --kernel epeck
contains out.txt "more made and removed again"
expect 0 "and its result is a Delaunay mesh" -- "$tool" check pig_epeck.off
expect 1 "bad --redundant-splits" -- "$tool" refine "$data/pig.off" x.off --redundant-splits maybe

if [[ $failures -ne 0 ]]; then
  echo "$failures check(s) failed"
  exit 1
fi
echo "all command-line checks passed"
