#!/bin/sh
# Title and end cards appear at the right frames, compared with golden frames through taxisim diff.
# 3 s at 2 frames/s = 7 frames at t = 0, 0.5 ... 3: a 2 s title card covers frames 0-3 (t < 2),
# a 1 s end card frames 4-6 (t >= 2). TAXISIM_UPDATE_GOLDENS=1 rewrites tests/golden/cards/.
# Usage: test_cards.sh TAXISIM SOURCE_DIR
SUITE=cards
. "$(dirname "$0")/common.sh" "$@"
lc="$src/scenarios/lane_change_heavy_fwd.ini"
g="$src/tests/golden/cards"
run() { name=$1; shift; "$bin" run "$lc" -o "$tmp/$name" --width 320 --height 180 --fps 2 --end 3 --no-video --quiet "$@"; }
same() { "$bin" diff "$1" "$2" --max-diff-ratio 0.0005 --quiet >/dev/null; }
# different: exit status 1 exactly (2 is an error of the comparison, which must not pass)
differs() { "$bin" diff "$1" "$2" --max-diff-ratio 0.0005 --quiet >/dev/null; [ $? -eq 1 ]; }
run title --title-card 2 --end-card 0
run none --title-card 0 --end-card 0
run end --title-card 0 --end-card 1
f() { echo "$tmp/$1/lane_change_heavy_fwd/frames/frame_00000$2.png"; }
if [ "${TAXISIM_UPDATE_GOLDENS:-0}" = 1 ]; then
  update_golden "$(f title 1)" "$g/title_t0.5.png"
  update_golden "$(f end 6)" "$g/end_t3.png"
fi
same "$(f title 1)" "$g/title_t0.5.png"; check "title card at 0.5 s matches its golden" $?
same "$(f end 6)" "$g/end_t3.png"; check "end card at 3 s matches its golden" $?
for k in 0 1 2 3; do
  differs "$(f title $k)" "$(f none $k)"; check "title card on frame $k (t < 2 s)" $?
done
for k in 4 5 6; do
  same "$(f title $k)" "$(f none $k)"; check "no title card on frame $k" $?
done
for k in 0 1 2 3; do
  same "$(f end $k)" "$(f none $k)"; check "no end card on frame $k" $?
done
for k in 4 5 6; do
  differs "$(f end $k)" "$(f none $k)"; check "end card on frame $k (last second)" $?
done
# --start: no card unless asked; asked, it gets frames of its own before the window (1 s at 2 frames/s)
run win --start 2 --title-card 1 --end-card 0
run plain --start 2 --title-card 0 --end-card 0
run nocard --start 2 --end-card 0
w() { echo "$tmp/$1/lane_change_heavy_fwd/frames/frame_00000$2.png"; }
[ "$(ls "$tmp/win/lane_change_heavy_fwd/frames" | wc -l)" -eq 5 ]; check "--start 2 --title-card 1: 2 card frames + 3" $?
[ "$(ls "$tmp/nocard/lane_change_heavy_fwd/frames" | wc -l)" -eq 3 ]; check "--start 2: no card, 3 frames" $?
for k in 0 1; do
  differs "$(w win $k)" "$(w plain 0)"; check "--start: card frame $k before the window" $?
done
for k in 0 1 2; do
  same "$(w win $((k + 2)))" "$(w plain $k)"; check "--start: window frame $k without the card" $?
  same "$(w nocard $k)" "$(w plain $k)"; check "--start without --title-card: frame $k has no card" $?
done
"$bin" run "$lc" -o "$tmp/bad" --title-card 61 --quiet 2>/dev/null
[ $? -eq 2 ]; check "--title-card 61: exit 2" $?
differs "$(f title 0)" "$tmp/nonexistent.png"; [ $? -ne 0 ]; check "differs does not pass a comparison that failed (exit 2)" $?
finish
