# Sourced by the device test scripts (after `emulator` and `fail` are set):
# start_emulator ARGS... starts rins-emulator in the background, its output
# in emu.txt, and sets `port`; it is killed when the script exits, whatever
# happens, unless wait_emulator has seen it exit (--once).
emu_pid=
stop_emulator() { [ -n "$emu_pid" ] && kill "$emu_pid" 2>/dev/null || true; }
trap stop_emulator EXIT
start_emulator() {
  "$emulator" "$@" > emu.txt 2>&1 &
  emu_pid=$!
  for _ in $(seq 50); do grep -q "listening on" emu.txt && break; sleep 0.1; done
  port=$(sed -n 's|.*listening on tcp://127\.0\.0\.1:\([0-9]*\).*|\1|p' emu.txt)
  [ -n "$port" ] || fail "emulator did not start: $(cat emu.txt)"
}
wait_emulator() {
  wait "$emu_pid" || true
  emu_pid=
}
