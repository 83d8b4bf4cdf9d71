#!/usr/bin/env bash
# Installs the built framework into a scratch prefix, builds the example
# plugin against it with find_package(imanav), and checks that the installed
# imanav finds its built-in plugins and loads the new one.
set -euo pipefail
build=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$here/example_plugin" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build" >/dev/null
listing=$(IMANAV_PLUGIN_PATH="$work/build/plugins" "$work/prefix/bin/imanav" plugins)
echo "$listing" | grep -q "^example_speed_monitor (fusion, v1.0.0)" || { echo "example plugin not listed"; echo "$listing"; exit 1; }
echo "$listing" | grep -q "^ukf (filter" || { echo "installed imanav does not find its built-in plugins"; exit 1; }
echo "$listing" | grep -q "param limit : double \[m/s\] = 30" || { echo "example plugin parameters missing"; exit 1; }
test -x "$work/prefix/share/imanav/tools/plot_run.py" || { echo "imanav plot: plot_run.py not installed"; exit 1; }
echo "out-of-tree plugin: built against $work/prefix and loaded"
