#!/usr/bin/env bash
# Runs the pqh binary on good and bad inputs: bad input exits 2 with one line on stderr naming why.
set -euo pipefail
pqh=${1:?usage: cli_test.sh PATH_TO_PQH}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect_bad NAME EXPECTED_SUBSTRING -- ARGS... (stdin from $work/in)
expect_bad() {
  local name=$1 needle=$2
  shift 3
  local code=0
  "$pqh" "$@" <"$work/in" >"$work/out" 2>"$work/err" || code=$?
  local lines
  lines=$(wc -l <"$work/err")
  if [ "$code" -ne 2 ]; then fail "$name: exit $code, expected 2"; return; fi
  if [ "$lines" -ne 1 ]; then fail "$name: $lines lines on stderr, expected 1: $(cat "$work/err")"; return; fi
  if ! grep -qF -- "$needle" "$work/err"; then fail "$name: stderr '$(cat "$work/err")' lacks '$needle'"; return; fi
  if [ -s "$work/out" ]; then fail "$name: wrote to stdout on bad input"; return; fi
  passes=$((passes + 1))
}

bad_points() { # NAME NEEDLE TEXT: the text as a points file on stdin, for every subcommand that reads one
  printf '%b' "$3" >"$work/in"
  for command in quality exact check; do
    expect_bad "$1 ($command)" "$2" -- "$command" -
  done
}

bad_points empty "empty input" ""
bad_points garbage "dimension 'hello'" "hello world\n"
bad_points dimension "dimension 12 is outside 2..8" "12\n1\n1 2 3 4 5 6 7 8 9 10 11 12\n"
bad_points count "point count 'x'" "3\nx\n"
bad_points few "fewer points than the count: expected 3, found 1" "2\n3\n1 2\n"
bad_points more "more points than the count 1" "2\n1\n1 2\n3 4\n"
bad_points coordinates "point 0 has 3 coordinates, expected 2" "2\n1\n1 2 3\n"
bad_points nan "NaN is not allowed" "2\n1\nnan 2\n"
bad_points inf "Inf is not allowed" "2\n1\n1 inf\n"
bad_points overflow "overflows a double" "2\n1\n1 1e999\n"
bad_points absurd "exceeds the limit" "6\n999999999999\n1 2 3 4 5 6\n"
bad_points binary "is not a number" "2\n1\n\x01\x02 \xff\n"
bad_points json-garbage "not valid JSON" "{not json"
bad_points zero-normal "contacts[0].normal: zero normal" '{"contacts":[{"position":[0,0,0],"normal":[0,0,0]}]}'
bad_points mu "friction: mu must be finite and >= 0" '{"contacts":[{"position":[0,0,0],"normal":[0,0,1]}],"friction":-1}'
bad_points k "edges: k must be >= 3" '{"contacts":[{"position":[0,0,0],"normal":[0,0,1]}],"edges":2}'

: >"$work/in"
expect_bad missing-file "cannot open file" -- quality "$work/does-not-exist"
expect_bad unknown-command "pqh --help" -- frobnicate
expect_bad bad-object "--object" -- grasp --object torus
expect_bad bad-edges "--edges" -- grasp --edges 2
expect_bad minkowski-cap "more than the limit of 4194304" -- grasp --contacts 8 --edges 8 --wrench-set minkowski

# pqh grasp prints 4 x 32 six-dimensional wrenches that qconvex accepts.
"$pqh" grasp --object bar --contacts 4 --edges 32 --friction 0.5 --seed 1 >"$work/grasp.txt"
if [ "$(sed -n 1p "$work/grasp.txt" | cut -d' ' -f1)" != 6 ]; then fail "grasp: dimension line"; else passes=$((passes + 1)); fi
if [ "$(sed -n 2p "$work/grasp.txt")" != 128 ]; then fail "grasp: count line"; else passes=$((passes + 1)); fi
if [ "$(tail -n +3 "$work/grasp.txt" | awk 'NF == 6' | wc -l)" != 128 ]; then fail "grasp: 128 rows of 6"; else passes=$((passes + 1)); fi
if command -v qconvex >/dev/null; then
  if qconvex s <"$work/grasp.txt" >/dev/null 2>"$work/qerr"; then passes=$((passes + 1)); else fail "qconvex rejects pqh grasp output: $(head -1 "$work/qerr")"; fi
fi
# Same seed, same bytes; another seed, other bytes.
"$pqh" grasp --object bar --contacts 4 --edges 32 --friction 0.5 --seed 1 | cmp -s - "$work/grasp.txt" && passes=$((passes + 1)) || fail "grasp: not deterministic"
"$pqh" grasp --object bar --contacts 4 --edges 32 --friction 0.5 --seed 2 | cmp -s - "$work/grasp.txt" && fail "grasp: seed ignored" || passes=$((passes + 1))
# --stream: three sets back to back give three JSON lines, in order, with 1 or 2 threads alike;
# a bad set anywhere exits 2 naming it.
printf '2\n3\n1 0\n-1 1\n-1 -1\n\n3 second\n4\n1 0 0\n0 1 0\n0 0 1\n-1 -1 -1\n2\n3\n5 0\n6 1\n6 -1\n' >"$work/stream.txt"
"$pqh" quality --stream "$work/stream.txt" >"$work/one.jsonl"
"$pqh" quality --stream --threads 2 "$work/stream.txt" >"$work/two.jsonl"
if [ "$(wc -l <"$work/one.jsonl")" = 3 ] && [ "$(sed -n 2p "$work/one.jsonl" | grep -c '"dimension":3')" = 1 ] &&
   [ "$(sed -n 3p "$work/one.jsonl" | grep -c '"quality":-5')" = 1 ]; then passes=$((passes + 1)); else fail "stream: $(cat "$work/one.jsonl")"; fi
# Same answers whatever the thread count (only the timings differ).
if diff <(sed 's/"seconds":[^,}]*//' "$work/one.jsonl") <(sed 's/"seconds":[^,}]*//' "$work/two.jsonl") >/dev/null; then passes=$((passes + 1)); else fail "stream: threads change the answers"; fi
printf '2\n3\n1 0\n-1 1\n-1 -1\n2\n2\n1 0\n' >"$work/in"
expect_bad stream-short-set "set 2 (line 6): fewer points than the count" -- quality --stream -
printf '' >"$work/in"
expect_bad stream-empty "the stream holds no point set" -- quality --stream -
expect_bad threads-zero "--threads" -- quality --threads 0 -

# pqh grasp --mesh: every good object of corpus/meshes/ gives a grasp that pqh quality reads, and
# every broken file exits 2 with its reason.
meshes="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../corpus/meshes" && pwd)"
for object in 20mm-xyz-cube.stl cylinder.stl busted.STL angle_block.STL featuretype.STL idler_riser.STL \
              tetrahedron.stl box.obj negative_indices.obj tube.obj comments.off whitespace.off cube_inward.off \
              cube_mixed_orientation.off cube_ascii.ply cube_binary.ply; do
  if "$pqh" grasp --mesh "$meshes/$object" --contacts 4 --edges 8 --seed 1 2>"$work/err" >"$work/mesh.txt" &&
     "$pqh" quality - <"$work/mesh.txt" >"$work/mesh.json" 2>>"$work/err" && grep -q '"quality":' "$work/mesh.json" &&
     [ "$(sed -n 2p "$work/mesh.txt")" = 32 ]; then
    passes=$((passes + 1))
  else
    fail "grasp --mesh $object: $(head -c 300 "$work/err")"
  fi
done
: >"$work/in"
expect_bad mesh-empty-obj "empty.obj: empty: the file holds no vertices and no faces" -- grasp --mesh "$meshes/empty.obj"
expect_bad mesh-empty-stl "empty.stl: empty: the file holds no vertices and no faces" -- grasp --mesh "$meshes/empty.stl"
expect_bad mesh-soup "soup.stl: open surface" -- grasp --mesh "$meshes/soup.stl"
expect_bad mesh-teapot "teapot.stl: open surface" -- grasp --mesh "$meshes/teapot.stl"
expect_bad mesh-multibody "multibody.stl: several bodies" -- grasp --mesh "$meshes/multibody.stl"
expect_bad mesh-rabbit "rabbit.obj: several bodies" -- grasp --mesh "$meshes/rabbit.obj"
expect_bad mesh-not-convex "not_convex.obj: non-manifold surface" -- grasp --mesh "$meshes/not_convex.obj"
expect_bad mesh-notenoughindices "notenoughindices.obj: face 0 has 2 vertices" -- grasp --mesh "$meshes/notenoughindices.obj"
expect_bad mesh-zero-index "face index 0 (OBJ indices start at 1)" -- grasp --mesh "$meshes/zero_index.obj"
expect_bad mesh-index-range-obj "refers to vertex 8, but the file has 8 vertices" -- grasp --mesh "$meshes/index_out_of_range.obj"
expect_bad mesh-negative-obj "a negative index" -- grasp --mesh "$meshes/negative_index_before_first.obj"
expect_bad mesh-degenerate "uses one vertex twice" -- grasp --mesh "$meshes/degenerate_face.obj"
expect_bad mesh-index-range-off "refers to vertex 9, but the file has 8 vertices" -- grasp --mesh "$meshes/index_out_of_range.off"
expect_bad mesh-negative-off "negative vertex index -1" -- grasp --mesh "$meshes/negative_index.off"
expect_bad mesh-inf "'1e999' overflows a double" -- grasp --mesh "$meshes/inf_vertex.off"
expect_bad mesh-nan "NaN or Inf" -- grasp --mesh "$meshes/nan_vertex.stl"
expect_bad mesh-huge-count "asks for 2000000000 vertices" -- grasp --mesh "$meshes/huge_count.off"
expect_bad mesh-binary-off "binary OFF is not supported" -- grasp --mesh "$meshes/binary.off"
expect_bad mesh-self-intersecting "the surface intersects itself" -- grasp --mesh "$meshes/self_intersecting.off"
expect_bad mesh-zero-volume "zero volume" -- grasp --mesh "$meshes/zero_volume.off"
expect_bad mesh-truncated "neither ASCII STL" -- grasp --mesh "$meshes/truncated.stl"
expect_bad mesh-ply-list "list count type 'uint' is not supported" -- grasp --mesh "$meshes/wide_list_count.ply"
expect_bad mesh-ply-element "claims 99999999999 items" -- grasp --mesh "$meshes/huge_element.ply"
expect_bad mesh-ply-format "unreadable or damaged PLY file" -- grasp --mesh "$meshes/unknown_format.ply"
expect_bad mesh-missing "cannot open file" -- grasp --mesh "$work/none.stl"
expect_bad mesh-extension "unknown mesh format" -- grasp --mesh "$meshes/README.md"
expect_bad mesh-and-object "excludes" -- grasp --mesh "$meshes/box.obj" --object bar
expect_bad mesh-odd-antipodal "3 is odd" -- grasp --mesh "$meshes/box.obj" --sampler antipodal --contacts 3
expect_bad antipodal-object "--sampler antipodal needs --mesh" -- grasp --object bar --sampler antipodal
# An inward-facing mesh is reoriented, and stderr says so; the seed reproduces the bytes.
"$pqh" grasp --mesh "$meshes/cube_inward.off" --seed 4 >"$work/inward.txt" 2>"$work/err"
grep -q "faces pointed inward; reversed them to face outward" "$work/err" && passes=$((passes + 1)) || fail "inward note: $(cat "$work/err")"
"$pqh" grasp --mesh "$meshes/cube_inward.off" --seed 4 2>/dev/null | cmp -s - "$work/inward.txt" && passes=$((passes + 1)) || fail "grasp --mesh: not deterministic"
"$pqh" grasp --mesh "$meshes/cube_inward.off" --seed 5 2>/dev/null | cmp -s - "$work/inward.txt" && fail "grasp --mesh: seed ignored" || passes=$((passes + 1))
# The JSON names the units and pqh quality reads it; --unit-scale scales lengths and torque_scale
# alike, so the quality stays the same.
"$pqh" grasp --mesh "$meshes/20mm-xyz-cube.stl" --json --seed 2 >"$work/mm.json"
grep -q '"scale": "as in the file"' "$work/mm.json" && passes=$((passes + 1)) || fail "grasp --mesh --json: no scale"
"$pqh" grasp --mesh "$meshes/20mm-xyz-cube.stl" --json --seed 2 --unit-scale 0.001 >"$work/m.json"
grep -q '"scale": "file units x 0.001"' "$work/m.json" && passes=$((passes + 1)) || fail "grasp --unit-scale: scale $(grep scale "$work/m.json")"
q_mm=$("$pqh" quality "$work/mm.json" | grep -o '"quality":[^,]*' | cut -d: -f2)
q_m=$("$pqh" quality "$work/m.json" | grep -o '"quality":[^,]*' | cut -d: -f2)
if awk -v a="$q_mm" -v b="$q_m" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 1e-9) }'; then passes=$((passes + 1)); else fail "unit scale changes the quality: $q_mm vs $q_m"; fi
"$pqh" grasp --mesh "$meshes/box.obj" --sampler antipodal --contacts 4 --edges 8 --seed 1 | "$pqh" quality - | grep -q '"force_closure":true' &&
  passes=$((passes + 1)) || fail "two antipodal pairs on the cube are not force closure"

# Threshold queries: bad values exit 2; a threshold far above Q answers above false, stopped early.
printf '2\n4\n-1 -1\n1 -1\n1 1\n-1 1\n' >"$work/in"
expect_bad threshold-inf "--threshold must be a finite number" -- quality --threshold inf -
expect_bad threshold-nan "--threshold must be a finite number" -- quality --threshold nan -
expect_bad threshold-text "--threshold" -- quality --threshold high -
expect_bad threshold-qhull "need a core algorithm" -- quality --algorithm qhull --threshold 0.5 -
expect_bad max-expansions-negative "--max-expansions" -- quality --max-expansions -1 -
"$pqh" quality --threshold 0.5 - <"$work/in" | grep -q '"above":true' && passes=$((passes + 1)) || fail "square: Q = 1 > 0.5 not above"
"$pqh" quality --threshold 1.5 - <"$work/in" | grep -q '"above":false' && passes=$((passes + 1)) || fail "square: Q = 1 <= 1.5 not below"
"$pqh" grasp --object bar --contacts 4 --edges 8 --seed 3 >"$work/bar.txt"
"$pqh" quality --threshold 1 "$work/bar.txt" | grep -q '"stopped_by":"threshold"' && passes=$((passes + 1)) || fail "bar grasp: threshold 1 did not stop early"
"$pqh" quality --max-expansions 1 "$work/bar.txt" | grep -q '"stopped_by":"max_expansions"' && passes=$((passes + 1)) || fail "bar grasp: --max-expansions 1 did not stop"
# --cone-bracket: the true friction cones' quality between the inscribed and circumscribed pyramids.
json_number() { grep -o "\"$1\":[^,}]*" | head -1 | cut -d: -f2; }
"$pqh" grasp --object bar --contacts 4 --edges 8 --seed 1 --cone-bracket >"$work/bracket.json"
[ "$(wc -l <"$work/bracket.json")" -eq 1 ] && passes=$((passes + 1)) || fail "grasp --cone-bracket: not one line"
lower=$(json_number true_cone_lower <"$work/bracket.json")
upper=$(json_number true_cone_upper <"$work/bracket.json")
if awk -v a="$lower" -v b="$upper" 'BEGIN { exit !(a > 0 && a < b) }'; then passes=$((passes + 1)); else fail "cone bracket [$lower, $upper]"; fi
grep -q '"certified":true' "$work/bracket.json" && grep -q '"circumscribed":{' "$work/bracket.json" &&
  grep -q '"edges":8' "$work/bracket.json" && passes=$((passes + 1)) || fail "grasp --cone-bracket keys: $(cat "$work/bracket.json")"
# pqh quality --cone-bracket on the same grasp's JSON: its own quality line plus the same bracket.
"$pqh" grasp --object bar --contacts 4 --edges 8 --seed 1 --json >"$work/bracket-grasp.json"
"$pqh" quality --cone-bracket "$work/bracket-grasp.json" >"$work/bracket-quality.json"
"$pqh" quality "$work/bracket-grasp.json" >"$work/plain-quality.json"
[ "$(json_number true_cone_lower <"$work/bracket-quality.json")" = "$lower" ] &&
  [ "$(json_number true_cone_upper <"$work/bracket-quality.json")" = "$upper" ] &&
  [ "$(json_number quality <"$work/bracket-quality.json")" = "$(json_number quality <"$work/plain-quality.json")" ] &&
  passes=$((passes + 1)) || fail "quality --cone-bracket: $(cat "$work/bracket-quality.json")"
printf '2\n3\n1 0\n0 1\n-1 -1\n' >"$work/in"
expect_bad cone-points "--cone-bracket needs a grasp JSON file, not points" -- quality --cone-bracket -
printf '{"contacts":[{"position":[0,0,0],"normal":[0,0,0]}]}' >"$work/zero-normal.json"
: >"$work/in"
expect_bad cone-read-first "zero-normal.json: contacts[0].normal: zero normal" -- quality --cone-bracket "$work/bracket-grasp.json" "$work/zero-normal.json"
printf '{"contacts":[{"position":[0,0,0],"normal":[0,0,1]}],"friction":1.7e308,"edges":3}' >"$work/in"
expect_bad cone-overflow "friction: the circumscribed pyramid's mu / cos(pi/k) overflows a double" -- quality --cone-bracket -
: >"$work/in"
expect_bad cone-qhull "qhull is the peer" -- grasp --cone-bracket --algorithm qhull
expect_bad cone-algorithm "--algorithm requires --cone-bracket" -- grasp --algorithm pqh

# --help exits 0 for every subcommand.
for command in quality exact check grasp bench; do
  "$pqh" "$command" --help >/dev/null 2>&1 && passes=$((passes + 1)) || fail "$command --help"
done

echo "cli: $passes passed, $failures failed"
[ "$failures" -eq 0 ]
