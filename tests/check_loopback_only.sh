#!/usr/bin/env bash
# Runs an integration or browser test inside the network rule's wrapper,
# check-loopback-only (../shared/tools/ beside the source tree, or
# LEGGED_LOOPBACK_CHECK at configure time), which fails the test when a
# packet leaves loopback. A test never runs unwrapped: without the wrapper
# it fails at once, saying where the wrapper was looked for.
#   check_loopback_only.sh WRAPPER COMMAND [ARG...]
set -u
wrapper=$1
shift
if [ ! -x "$wrapper" ]; then
  echo "error: $wrapper: check-loopback-only not found (configure with -DLEGGED_LOOPBACK_CHECK=PATH); integration tests do not run unwrapped" >&2
  exit 1
fi
exec "$wrapper" "$@"
