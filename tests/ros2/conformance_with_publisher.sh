#!/usr/bin/env bash
# conformance.ros2_imu / conformance.ros2_navsatfix: `imanav conformance`
# of a ROS 2 source plugin with ros2_sample_publisher feeding its two runs.
#   conformance_with_publisher.sh IMANAV PUBLISHER DOMAIN PLUGIN PARAMS_YAML imu|fix TOPIC
set -u
imanav=$1 publisher=$2 domain=$3 plugin=$4 params=$5 kind=$6 topic=$7
export IMANAV_DDS_DOMAIN=$domain
export IMANAV_DDS_CONFIG=${IMANAV_DDS_CONFIG:-$(cd "$(dirname "$0")/../.." && pwd)/configs/dds/loopback.xml}
"$publisher" "$kind" "$topic" 2 &
pub=$!
"$imanav" conformance "$plugin" --params "$params"
rc=$?
if [ $rc -ne 0 ]; then kill "$pub" 2>/dev/null; fi
wait "$pub"
prc=$?
if [ $rc -ne 0 ]; then exit $rc; fi
exit $prc
