#!/bin/sh
# ParaView.ClientServer driver, run inside xvfb-run: starts a pvserver with the plugin on a free
# port, renders the scene of TestClientServer.py from a pvpython client connected to it, then
# in pvbatch's built-in session, and requires the two screenshots to be identical, bit for bit
# (the server renders on its CPU and ships the image back losslessly). Ends the pvserver it
# started (by its pid) however the client ends.
# usage: RunClientServer.sh PVSERVER PVPYTHON PVBATCH SCRIPT PLUGIN SCANSHADE OUTDIR
pvserver=$1 pvpython=$2 pvbatch=$3 script=$4 plugin=$5 scanshade=$6 out=$7
rm -rf "$out" && mkdir -p "$out" || exit 1
pid=
trap '[ -n "$pid" ] && kill $pid 2>/dev/null' EXIT
# A port another test or program holds makes pvserver exit at once: try another.
for attempt in 1 2 3 4 5; do
  port=$(( (($$ * 7919 + attempt * 104729) % 20000) + 30000 ))
  "$pvserver" --server-port=$port > "$out/pvserver.log" 2>&1 &
  pid=$!
  i=0
  while [ $i -lt 60 ] && kill -0 $pid 2>/dev/null &&
    ! grep -q "Accepting connection" "$out/pvserver.log"; do
    sleep 0.5; i=$((i + 1))
  done
  grep -q "Accepting connection" "$out/pvserver.log" && break
  kill $pid 2>/dev/null; wait $pid 2>/dev/null; pid=
  echo "pvserver did not start on port $port (attempt $attempt)"; cat "$out/pvserver.log"
done
[ -n "$pid" ] || exit 1
status=0
"$pvpython" "$script" "$plugin" "$out" "$port" || status=1
# A client that failed before it connected leaves the server waiting for one: end it.
[ $status -eq 0 ] || kill $pid 2>/dev/null
wait $pid 2>/dev/null; pid=
# The server's log on failure: xvfb-test.sh retries when it shows that the X server failed.
[ $status -eq 0 ] || cat "$out/pvserver.log"
"$pvbatch" "$script" "$plugin" "$out" || status=1
for name in ScanlineFlat ScanlinePhong; do
  "$scanshade" compare "$out/client-server-$name.png" "$out/builtin-$name.png" --exact || status=1
done
exit $status
