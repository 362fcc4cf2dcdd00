#!/usr/bin/env bash
# End to end: runs the quickstart experiment, opens its report in headless Chromium, and checks that every embedded
# image decoded (the report's own load check), that every filmstrip's slider changes the displayed frame and its
# play button advances it (the report's own check, at report.html#check-filmstrips), that every 3D view draws a
# picture that is not blank and that moving its slider changes the picture (software WebGL; the report's own check,
# at report.html#check-3d; and on a page of 52 views, more than a browser keeps WebGL contexts), that each design's
# sheet is linked and written (c-cutout's, with its indices, prints on one page), that the 3D views add at most 1.5
# MB, that the page logged nothing to the console (no errors, no uncaught exceptions), that it names nothing to load
# from outside itself (it opens offline; Chromium's requests go to a dead proxy besides), and that a screenshot of
# it is not blank. Needs Debian's chromium (./setup.sh test installs it); exits 77 (CTest: skipped), saying so,
# without it.
#   tests/report/report_browser_test.sh GRIPPERLAB_EXE SOURCE_DIR
set -euo pipefail
exe=$(realpath "$1") src=$(realpath "$2")
command -v chromium >/dev/null || { echo "SKIPPED: chromium is missing (Debian package chromium)"; exit 77; }
tmp=$(mktemp -d /tmp/gripperlab-browser.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
"$exe" run "$src/experiments/quickstart.yaml" --out "$tmp/quickstart" >"$tmp/run.log" 2>&1 || { cat "$tmp/run.log"; exit 1; }
report="$tmp/quickstart/report.html"
[[ -s "$report" ]] || { echo "FAIL: no report at $report"; exit 1; }
# SwiftShader is Chromium's software WebGL; without the opt-in Chromium warns on the console that it falls back to it.
browse=(timeout 180 chromium --headless=new --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader
        --hide-scrollbars --user-data-dir="$tmp/profile" --proxy-server=http://127.0.0.1:9 --proxy-bypass-list='<-loopback>'
        --enable-logging=stderr --v=0 --virtual-time-budget=10000)
# page_check HASH ID: opens report.html#HASH and prints the element #ID that the page's own check filled in; fails
# when the page logged anything to the console.
page_check() {
  "${browse[@]}" --dump-dom "file://$report#$1" >"$tmp/$1.html" 2>"$tmp/$1.log"
  if grep -E "CONSOLE|Uncaught" "$tmp/$1.log" >&2; then echo "FAIL: report.html#$1 logged to the console" >&2; return 1; fi
  grep -o "id=\"$2\"[^>]*" "$tmp/$1.html" || true
}
attr() { sed -n "s/.*data-$1=\"\([0-9]*\)\".*/\1/p" <<<"$2"; }  # attr NAME ELEMENT: the number in data-NAME

check=$(page_check load image-check) || exit 1
loaded=$(attr loaded "$check") total=$(attr total "$check")
echo "images loaded: ${loaded:-?} of ${total:-?}"
[[ -n "$loaded" && "$loaded" == "$total" ]] || { echo "FAIL: not every image loaded ($check)"; exit 1; }
((total >= 10)) || { echo "FAIL: only $total images in the quickstart report (scene, designs, grasps expected)"; exit 1; }

films=$(page_check check-filmstrips film-check) || exit 1
count=$(attr films "$films") slid=$(attr slid "$films") played=$(attr played "$films")
echo "filmstrips: ${count:-?}, the slider moved the frame in ${slid:-?}, played ${played:-?}"
[[ -n "$count" ]] || { echo "FAIL: the filmstrip check did not run ($films)"; exit 1; }
((count >= 3)) || { echo "FAIL: only $count filmstrips in the quickstart report (one per representative grasp)"; exit 1; }
[[ "$slid" == "$count" && "$played" == "$count" ]] || { echo "FAIL: a slider or play button did not change the frame"; exit 1; }

views=$(page_check check-3d view-check) || exit 1
nviews=$(attr views "$views") drawn=$(attr drawn "$views") changed=$(attr changed "$views")
echo "3D views: ${nviews:-?}, drawn ${drawn:-?}, the slider changed the picture in ${changed:-?}"
[[ -n "$nviews" ]] || { echo "FAIL: the 3D view check did not run ($views)"; exit 1; }
((nviews == count)) || { echo "FAIL: $nviews 3D views for $count filmstrips (one each expected)"; exit 1; }
[[ "$drawn" == "$nviews" && "$changed" == "$nviews" ]] || { echo "FAIL: a 3D view was blank or did not follow its slider"; exit 1; }
# More views than a browser keeps WebGL contexts alive (about 16): the quickstart's grasps four times over.
perl -0777 -pe 's{(<h2>Grasps</h2>.*?)(<h2>)}{$1$1$1$1$2}s' "$report" >"$tmp/many.html"
many=$(report="$tmp/many.html" page_check check-3d view-check) || exit 1
echo "a page of $(attr views "$many") 3D views: drawn $(attr drawn "$many"), followed the slider $(attr changed "$many")"
(($(attr views "$many") == 4 * nviews)) && [[ "$(attr drawn "$many")" == "$(attr views "$many")" &&
  "$(attr changed "$many")" == "$(attr views "$many")" ]] || { echo "FAIL: a page of many 3D views lost some"; exit 1; }

# One file: no element or style outside the scripts loads anything from elsewhere (the scripts' texts name URLs as data).
outside=$(perl -0777 -pe 's{<script\b[^>]*>.*?</script>}{}gs; s{<a\s[^>]*>}{}g' "$report" |
          grep -Eio "(src|href|action|poster|srcset)=[\"']?[^\"' >]*|url\([^)]*\)|@import[^;]*" |
          grep -Eiv "=[\"']?(data:|#)|url\([\"']?(data:|#)" || true)
[[ -z "$outside" ]] || { echo "FAIL: the report loads from outside itself: $outside"; exit 1; }
# A design sheet per design, linked (the report's one link out: a page of its own, for the print shop).
links=$(grep -o 'href="quickstart-sheets/[^"]*\.html"' "$report" | sed 's/^href="//; s/"$//' || true)
nlinks=$(wc -w <<<"$links")
echo "design sheets linked: $nlinks"
((nlinks == 3)) || { echo "FAIL: $nlinks design sheets linked (the quickstart's three designs expected)"; exit 1; }
for l in $links; do [[ -s "$tmp/quickstart/$l" ]] || { echo "FAIL: the linked sheet $l is missing"; exit 1; }; done
# With its indices and their intervals, c-cutout's sheet still prints on one page.
"${browse[@]}" --no-pdf-header-footer --print-to-pdf="$tmp/sheet.pdf" "file://$tmp/quickstart/quickstart-sheets/c-cutout.html" \
  >/dev/null 2>&1 || true
pages=$(grep -a -o '/Count [0-9]*' "$tmp/sheet.pdf" 2>/dev/null | head -1 | grep -o '[0-9]*$' || echo 0)
echo "c-cutout's linked sheet prints on $pages page(s)"
[[ "$pages" == 1 ]] || { echo "FAIL: the report's sheet of c-cutout prints on $pages pages, not one"; exit 1; }
grep -q 'rotorcap, task side</td><td title="95% interval' "$tmp/quickstart/quickstart-sheets/c-cutout.html" ||
  { echo "FAIL: the report's sheet of c-cutout does not list its indices with their intervals"; exit 1; }
# What the 3D views add: three.js, the meshes, the viewer and each view's frames.
without=$(perl -0777 -pe 's{<div class="view3d".*?</script></div>}{}gs; s{<script type="(text/plain|application/json|module)"[^>]*id="glab-.*?</script>}{}gs; s{<script type="module">.*?</script>}{}gs' "$report" | wc -c)
added=$(($(stat -c %s "$report") - without))
echo "the 3D views add $added bytes to $(stat -c %s "$report")"
((added > 500000 && added <= 1500000)) || { echo "FAIL: the 3D views add $added bytes (rule: three.js and the views, at most 1.5 MB)"; exit 1; }
"${browse[@]}" --window-size=1280,2400 --screenshot="$tmp/shot.png" "file://$report" >/dev/null 2>&1
size=$(stat -c %s "$tmp/shot.png" 2>/dev/null || echo 0)
echo "screenshot: $size bytes"
((size > 40000)) || { echo "FAIL: the screenshot is missing or blank ($size bytes)"; exit 1; }
echo "PASS: the quickstart report opens offline in Chromium with every image, working filmstrips and 3D views, and no console output"
