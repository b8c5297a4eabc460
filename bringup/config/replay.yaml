# conbe-replay: stands in for both cameras by playing a dataset (docs/dataset.md) through the vision
# library (§4.1.1). Relative paths are resolved against this file's folder.
dataset: ../../build/datasets/condition1   # dataset folder or manifest.yaml (`cmake --build build --target datasets` generates the bundled ones)
mode: realtime                # realtime | scaled | lockstep
speed: 10.0                   # x; scaled mode only: dataset seconds per wall second
loop: false                   # start again at the end; stamps and seqs keep increasing
cameras: []                   # cameras to publish; empty: every camera of the dataset (head, hand)
vision_config: vision.yaml    # the vision: block (Table 4.1 thresholds, 80x60, 4-8/4-9 calibration)
terminal_topics: [motivation] # frames coming out here are done: lockstep flow control and the end of a run
lockstep_camera: hand         # the camera whose frames the terminal topics carry (dopamine uses the hand camera)
window: 8                     # frames; lockstep: frames in flight, < the Pipeline QoS depth of 32 so none is overwritten
wait_for_graph: true          # wait until features/<lockstep_camera> and the terminal topics are connected
graph_topics: []              # more topics to wait for (publisher and subscriber each), by name
graph_file: ""                # the launch's declared topics (sim.yaml: ${run_dir}/graph.json): wait for its chain too
settle_s: 1.0                 # s; after discovery shows the graph, time for the others' endpoints to match each other
wait_timeout_s: 20.0          # s; lockstep exits non-zero if the pipeline is not connected by then
end_timeout_s: 10.0           # s; how long to wait for the last frame to come out of the pipeline
progress: true                # a progress line on stderr when it is a terminal
read_ahead: 2                 # frames; each camera decodes ahead on its own thread (nice +5); 0: on the spin thread when due
