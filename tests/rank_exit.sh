#!/bin/sh
# rank_exit.sh DIR COMMAND...: runs COMMAND (one MPI rank under mpirun) and writes its exit code
# to DIR/rc.<rank>, for tests that signal mpirun itself: mpirun then reports its own exit code
# (Open MPI: 1), not the ranks'. The stop signals are ignored here, not in COMMAND: a program
# that installs its own handlers (shrike) gets them; mpirun signals the whole process group.
dir=$1
shift
trap '' TERM INT USR1 USR2
"$@"
rc=$?
echo "$rc" > "$dir/rc.${OMPI_COMM_WORLD_RANK:-${PMI_RANK:-0}}"
exit "$rc"
