#!/usr/bin/env bash
# expect.sh CODE REGEX COMMAND...: passes when COMMAND exits with CODE and its output
# (stdout and stderr) matches the extended regular expression REGEX.
code=$1 regex=$2
shift 2
out=$("$@" 2>&1)
rc=$?
printf '%s\n' "$out"
if [ "$rc" != "$code" ]; then echo "expect.sh: exit code $rc, expected $code"; exit 1; fi
if ! grep -Eq -- "$regex" <<<"$out"; then echo "expect.sh: output does not match /$regex/"; exit 1; fi
