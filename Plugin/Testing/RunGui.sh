#!/bin/sh
# ParaView.GUI driver, run inside xvfb-run: starts the real paraview with the plugin auto-loaded
# from PV_PLUGIN_PATH and --script=GuiScript.py, waits for the script, grabs the screen, ends
# the paraview it started (by its pid).
# usage: RunGui.sh PARAVIEW PVPYTHON GUI_SCRIPT GRAB_SCRIPT PLUGIN_DIR OUTDIR
paraview=$1 pvpython=$2 script=$3 grab=$4 plugins=$5 out=$6
rm -rf "$out" && mkdir -p "$out" || exit 1
export PV_PLUGIN_PATH="$plugins" SCANSHADE_GUI_OUT="$out"
"$paraview" --dr --script="$script" > "$out/paraview.log" 2>&1 &
pid=$!
i=0
while [ ! -f "$out/done" ] && [ $i -lt 100 ] && kill -0 $pid 2>/dev/null; do
  sleep 1; i=$((i + 1))
done
sleep 4 # let the GUI repaint its panels after the script
status=0
"$pvpython" "$grab" "$out/paraview-gui.png" "$out/view.png" || status=1
kill $pid 2>/dev/null; wait $pid 2>/dev/null
if [ "$(cat "$out/done" 2>/dev/null)" != "ok" ]; then
  echo "GUI script: $(cat "$out/done" 2>/dev/null || echo 'did not finish')"; cat "$out/paraview.log"
  status=1
fi
exit $status
