#!/usr/bin/env bash
# Seeds each fuzz target's corpus with every shipped file of its format.
set -euo pipefail
cd "$(dirname "$0")"
mkdir -p corpus/robot_yaml corpus/pair_yaml corpus/scenario_yaml corpus/urdf
cp ../robots/*.yaml corpus/robot_yaml/
cp ../robots/pairs/*.yaml corpus/pair_yaml/
cp ../robots/scenarios/*.yaml corpus/scenario_yaml/
cp ../robots/urdf/*.urdf corpus/urdf/
