#!/usr/bin/env bash
# Checks of the ringtoss executable that need a real process: its stdout on a full device,
# stdin from /dev/zero under a memory limit, Ctrl-C (SIGINT) during a long run.
#   cli_checks.sh RINGTOSS SOURCE_DIR CHECK
set -uo pipefail
ringtoss=$1
source_dir=$2
check=$3
scene=$source_dir/scenes/ring_toss.yaml
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

fail() { echo "FAIL ($check): $*" >&2; exit 1; }
expect_status() { [[ $1 == "$2" ]] || fail "exit status $1, expected $2; stderr: $(cat "$tmp/err")"; }
expect_err() { [[ $(cat "$tmp/err") == "$1" ]] || fail "stderr: '$(cat "$tmp/err")', expected '$1'"; }

case $check in
  stdout_full)
    # Output that cannot be written is a failure (it used to exit 0).
    "$ringtoss" -c "echo hello" >/dev/full 2>"$tmp/err"
    expect_status $? 1
    expect_err "ringtoss: error: cannot write standard output: No space left on device"
    "$ringtoss" "$scene" -c state >/dev/full 2>"$tmp/err"
    expect_status $? 1
    ;;
  stdin_dev_zero)
    # Under a 2 GB address-space limit, stdin from /dev/zero: one located error, quickly. (ASan
    # reserves terabytes of shadow address space, so a sanitizer build runs without the limit.)
    limit=2000000
    [[ ${RINGTOSS_SANITIZED:-} == 1 ]] && limit=unlimited
    (ulimit -v $limit; timeout 30 "$ringtoss" </dev/zero >/dev/null 2>"$tmp/err")
    expect_status $? 1
    expect_err "<stdin>:1: error: line longer than 65536 bytes (not a script?)"
    ;;
  interrupt_run)
    # Ctrl-C stops `run` (it ran on for minutes): the script stops with an error, at once.
    "$ringtoss" "$scene" -c "run 3600" -c "echo not reached" >"$tmp/out" 2>"$tmp/err" &
    pid=$!
    sleep 2
    kill -INT $pid
    for _ in $(seq 50); do kill -0 $pid 2>/dev/null || break; sleep 0.1; done
    if kill -0 $pid 2>/dev/null; then kill -9 $pid; fail "still running 5 s after SIGINT"; fi
    wait $pid
    expect_status $? 1
    grep -Eq '^-c:1: error: run: interrupted \(Ctrl-C\) at t_s [0-9]+\.[0-9]+ of 3600\.000000; the state is the last step.s$' "$tmp/err" ||
      fail "stderr: $(cat "$tmp/err")"
    [[ ! -s $tmp/out ]] || fail "stdout: $(cat "$tmp/out")"
    ;;
  *) fail "unknown check" ;;
esac
