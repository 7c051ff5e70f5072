#!/usr/bin/env bash
# expect_usage.sh MESSAGE COMMAND...
# Runs COMMAND (a binary given a bad command line) and passes only when it exits 64 (EX_USAGE)
# and its stderr contains MESSAGE: a bad number is an error with a message, never taken as 0.
set -u
message=$1
shift
err=$("$@" 2>&1 >/dev/null)
rc=$?
if [ "$rc" -ne 64 ]; then
  echo "FAIL: exit status $rc, not 64: $*"
  echo "$err"
  exit 1
fi
case "$err" in
  *"$message"*) echo "ok: exit 64: $err" ;;
  *) echo "FAIL: stderr lacks '$message': $err"; exit 1 ;;
esac
