#!/usr/bin/env bash
# Runs a browser test in a network namespace of its own whose only
# interface is loopback, when this user may make one (root, unshare and ip
# present): the match, the view's server and Chromium then reach each other
# on 127.0.0.1 and nothing can leave the machine, whatever Chromium tries
# (it sends an IPv6 neighbour solicitation now and then that no flag
# stops). Otherwise the command runs as it is.
#   loopback_only_netns.sh COMMAND [ARG...]
set -u
if [ "$(id -u)" -eq 0 ] && command -v unshare >/dev/null 2>&1 && command -v ip >/dev/null 2>&1 &&
   unshare --net true 2>/dev/null; then
  exec unshare --net bash -c 'ip link set lo up && exec "$@"' browser-test "$@"
fi
exec "$@"
