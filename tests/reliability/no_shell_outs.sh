#!/bin/bash
# Security basics (issue 7): no shell-outs with user-supplied strings. The
# product's code (algorithms, datasets, evaluation, workbench) may start a
# process only at the places listed here, each with a fixed command:
#   evaluation/sections/environment.cpp  git rev-parse of the build's own source tree
#   evaluation/crash_safety.cpp          fork() of the report itself (no exec)
# Anything else that runs a shell or a program fails this test.
root="${1:?usage: no_shell_outs.sh SOURCE_DIR}"
allowed='^(evaluation/sections/environment\.cpp|evaluation/crash_safety\.cpp):'
hits=$(cd "$root" && grep -rnE '\b(system|popen|execl|execlp|execle|execv|execvp|execvpe|posix_spawnp?|fork)[[:space:]]*\(|QProcess|std::system' \
         --include='*.cpp' --include='*.h' algorithms datasets evaluation workbench | grep -vE "$allowed" | grep -vE '^[^:]+:[0-9]+:[[:space:]]*//')
if [ -n "$hits" ]; then
  echo "process starts outside the allowed list:"
  echo "$hits"
  exit 1
fi
echo "no shell-outs besides the fixed commands listed in $0"
