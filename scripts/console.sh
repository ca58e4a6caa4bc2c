#!/usr/bin/env bash
# Installs what is missing, builds, and opens the console on the simulated
# classroom. Arguments go to classmate-console (e.g. --world FILE).
# Without a display it runs under xvfb-run (use --screenshot OUT.png there).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh"
console="${BUILD_DIR:-$root/build}/gui/classmate-console"
if [[ -z "${DISPLAY:-}" && -z "${WAYLAND_DISPLAY:-}" ]]; then
  echo "console: no display; running under xvfb-run (add --screenshot OUT.png to see it)" >&2
  exec xvfb-run -a -s "-screen 0 1600x1000x24" "$console" "$@"
fi
exec "$console" "$@"
