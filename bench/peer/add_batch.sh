#!/bin/sh
# ./add_batch.sh SCRATCH — add p3p::solve_batch (widest lanes and 4 lanes) to a scratch copy
# of the peer harness (the side-by-side C++ timing of p3p::solve against PoseLib, Lambda Twist
# and Ding's solver, kept outside the repository with the peers' sources), then rebuild it there:
#   cd SCRATCH && P3P_ROOT=<p3p checkout> ./build.sh build_o3 && ./build_o3/bench time 100000 10
# The two entries print as "project_batch (widest lanes)" and "project_batch (4 lanes)".
set -e
D=${1:?scratch dir of the peer harness}; H=$(cd "$(dirname "$0")" && pwd)
[ -f "$D/main.cpp" ] && [ -f "$D/build.sh" ] || { echo "$D holds no peer harness: run its setup.sh first"; exit 1; }
cp "$H/s_project_batch.cpp" "$D/"
grep -q make_project_batch "$D/common.hpp" || printf 'Solver* make_project_batch();\nSolver* make_project_batch4();\n' >>"$D/common.hpp"
grep -q make_project_batch "$D/main.cpp" ||
  sed -i 's|^  v.emplace_back(make_project_complete());|&\n  v.emplace_back(make_project_batch());\n  v.emplace_back(make_project_batch4());|' "$D/main.cpp"
grep -q s_project_batch "$D/build.sh" ||
  sed -i 's|^g++ $FLAGS -c s_noop.cpp -o $OUT/s_noop.o &|g++ $FLAGS -I$P3P_ROOT/include -c s_project_batch.cpp -o $OUT/s_project_batch.o \&\n&|' "$D/build.sh"
grep -q make_project_batch "$D/main.cpp" && grep -q s_project_batch "$D/build.sh" || { echo "the harness's layout changed: add the two entries by hand"; exit 1; }
echo "solve_batch entries added to $D"
