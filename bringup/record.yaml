# Records every topic of a running robot to MCAP (issue 15; docs/recording.md), beside its launch:
#   conbe-launch bringup/sim.yaml dataset:=build/datasets/condition1 &
#   conbe-launch bringup/record.yaml record.output:=run.mcap [record.topics:='[features/*, emotion]']
# conbe-launch has no conditional components (a `record:=true` switch), so the recorder is a launch
# file of its own; its metadata names sim.yaml as what ran (record.launch_file:=... for another).
description: conbe-record - every topic to an MCAP file (profile ros2, zstd chunks)
components:
  - name: record
    executable: conbe-record
    restart: never              # a restarted recorder would start a new file over the old one
    overrides: ["launch_file:=${config_dir}/sim.yaml"]
