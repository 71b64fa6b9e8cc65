#!/usr/bin/env bash
# furstudio's unattended modes (--screenshot, --measure-frames,
# --paint-stroke) on bad input: the error on stderr naming the file, a
# non-zero exit status, no picture written, and no dialog waiting for a
# person (a run that waits is stopped by `timeout` and fails here).
#
#   tests/editor/unattended_test.sh FURSTUDIO    (under xvfb-run, QT_QPA_PLATFORM=xcb)
set -u
furstudio=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '{"format": "fur-studio-preset", "version": 1, "name": 3}\n' > "$tmp/bad.json"
printf 'not a glTF file' > "$tmp/bad.glb"
printf '{"format": "fur-studio-scene", "version": 1, "preset": "leopard", "camera": {"eye": [1, 2, 3], "target": [1, 2, 3]}}\n' > "$tmp/bad.furscene"
passed=0
failed=0

# check NAME TEXT ARGS...: furstudio ARGS must fail within the limit with TEXT on stderr.
check() {
    local name=$1 text=$2
    shift 2
    rm -f "$tmp/shot.png"
    local start=$SECONDS
    timeout 30 "$furstudio" "$@" > "$tmp/out" 2> "$tmp/err"
    local status=$? took=$((SECONDS - start))
    local why=""
    if [ $status -eq 124 ]; then
        why="still running after 30 s (waiting for a person?)"
    elif [ $status -eq 0 ]; then
        why="exit status 0"
    elif ! grep -qF "$text" "$tmp/err"; then
        why="stderr does not name $text: $(head -c 400 "$tmp/err")"
    elif [ -e "$tmp/shot.png" ]; then
        why="a picture was written"
    fi
    if [ -z "$why" ]; then
        echo "ok: $name (exit $status in ${took} s)"
        passed=$((passed + 1))
    else
        echo "FAILED: $name: $why"
        failed=$((failed + 1))
    fi
}

check "a bad preset with --screenshot" "bad.json: /name" "$tmp/bad.json" --screenshot "$tmp/shot.png"
check "a bad mesh with --screenshot" "bad.glb" leopard --mesh "$tmp/bad.glb" --screenshot "$tmp/shot.png"
check "a bad preset with --measure-frames" "bad.json: /name" "$tmp/bad.json" --measure-frames 3
check "a bad preset with --paint-stroke" "bad.json: /name" --preset "$tmp/bad.json" \
    --paint-stroke "comb:10:0.4,0.5;0.6,0.5" --screenshot "$tmp/shot.png"
check "a bad scene with --screenshot" "bad.furscene: /camera/target" "$tmp/bad.furscene" --screenshot "$tmp/shot.png"
check "a bad scene given by --scene" "bad.furscene: /camera/target" --scene "$tmp/bad.furscene" --screenshot "$tmp/shot.png"
check "a missing preset with --screenshot" "missing.json" "$tmp/missing.json" --screenshot "$tmp/shot.png"

echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
