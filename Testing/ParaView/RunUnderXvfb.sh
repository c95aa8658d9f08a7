#!/usr/bin/env bash
# Run a command under xvfb-run, starting the X server again when the command could not connect to
# it: on a loaded machine Xvfb sometimes refuses the first client ("bad X server connection").
# Only that is retried; any other failure (an image that differs, an error) is the test's result.
#   RunUnderXvfb.sh COMMAND [ARGUMENTS...]
for attempt in 1 2 3; do
  output="$(xvfb-run -a "$@" 2>&1)"
  status=$?
  printf '%s\n' "$output"
  if [ "$status" -eq 0 ] || ! grep -qF "bad X server connection" <<<"$output"; then
    exit "$status"
  fi
  echo "RunUnderXvfb: the X server refused the connection (attempt $attempt); starting it again" >&2
  sleep 3
done
exit "$status"
