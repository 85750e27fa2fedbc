#!/usr/bin/env bash
# tessera report's page in headless Chromium: it loads without errors, its charts and images are
# present. With TESSERA_REPORT_SCREENSHOT=1 a screenshot is also taken (left in WORK_DIR to look
# at); each Chromium start costs seconds, so the ctest leaves it out.
# Usage: report_page_test.sh TESSERA_CLI CHROMIUM SOURCE_DIR WORK_DIR
set -euo pipefail
cli=$1 chromium=$2 src=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
"$cli" report "$src/bench/textured.json" -o "$work/report" --width 192 --height 128 > /dev/null
page="$work/report/index.html"
test -s "$work/report/report.json"
# report.json has what docs/architecture-model.md documents.
python3 - "$work/report/report.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
assert j["schema"] == "tessera-report/1"
for k in ("operations", "memory_per_unit", "traffic_per_frame", "texture_working_set", "stats"):
    assert k in j["frame"], k
assert len(j["frame"]["operations"]) == 15
for r in j["frame"]["operations"]:
    for k in ("stage", "ours", "thesis", "ours_how", "thesis_how", "why"):
        assert k in r, k
assert [r["chunk_size"] for r in j["sweep"]] == [8, 16, 32, 64, 128]
assert len(j["chunks"]) == j["frame"]["stats"]["chunks"]
assert all(len(c) == len(j["chunk_fields"]) for c in j["chunks"])
assert [m["per"] for m in j["maps"]].count("chunk") == 10
assert [m["per"] for m in j["maps"]].count("pixel") == 6
for k in ("cache_hit_rate", "shared_cache_hit_rate"):
    assert 0 < j["frame"]["texture_working_set"][k] <= 1, k
PY
if grep -q -E 'src="(https?:)?//|href="(https?:)?//' "$page"; then
  echo "the page refers to the network" >&2; exit 1
fi
flags=(--headless --no-sandbox --disable-gpu --no-first-run --disable-extensions
       --user-data-dir="$work/profile" --enable-logging=stderr --v=0)
timeout 120 "$chromium" "${flags[@]}" --dump-dom "file://$page" > "$work/dom.html" 2> "$work/chromium.log"
# Rendered: the parsed document has every section, the charts as SVG, the image and maps decoded.
for needle in '<h1>tessera report</h1>' 'Per-pixel maps' 'Operations per stage' \
              'Memory traffic per frame' 'Chunk size sweep' '</main>'; do
  grep -q "$needle" "$work/dom.html" || { echo "missing in the rendered page: $needle" >&2; exit 1; }
done
charts=$(grep -o '<svg class="chart"' "$work/dom.html" | wc -l)
images=$(grep -o '<img alt=' "$work/dom.html" | wc -l)
[ "$charts" -ge 7 ] || { echo "only $charts charts" >&2; exit 1; }
[ "$images" -ge 17 ] || { echo "only $images images" >&2; exit 1; }
if grep -E 'Uncaught|ERROR:.*(CONSOLE|console)|Failed to load' "$work/chromium.log" >&2; then
  echo "errors while loading the page" >&2; exit 1
fi
echo "report page: $charts charts, $images images"
if [ "${TESSERA_REPORT_SCREENSHOT:-0}" = 1 ]; then
  timeout 120 "$chromium" "${flags[@]}" --window-size=1280,3200 --hide-scrollbars \
    --screenshot="$work/screenshot.png" "file://$page" 2>> "$work/chromium.log"
  test -s "$work/screenshot.png"
  echo "screenshot $work/screenshot.png"
fi
