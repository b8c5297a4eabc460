#pragma once
// The named QoS profiles of design.md §3. Components pick a profile by intent; only the runtime
// knows what it means in DDS terms.
//
//   Pipeline     features, dopamine, motivation, factors: reliable, keep-last `pipeline_depth` (32),
//                volatile. Live: a reader that falls that far behind loses the oldest (stale) frames
//                and a writer never blocks. Lockstep replay keeps fewer frames in flight than the depth
//                (see components/replay), so nothing is lost.
//   State        emotion, behavior, matrices: reliable, transient-local, keep-last 1 (latched).
//   StateAll     a State topic read sample by sample: the latched one at start, then every one
//                (keep-last `pipeline_depth`), for a reader that must see each frame's (motion).
//   Command      joint targets: reliable, keep-last 1, volatile; the watchdog is the hardware's.
//   Diagnostics  reliable, keep-last 10, volatile.
//   Sensor       images for monitoring: best-effort readers, keep-last 1. The writers offer
//                reliability (Fast DDS 2.9.1 sends a best-effort writer's samples to a reader on the
//                same host over both shared memory and UDP; see DdsEntities::create_writer).
namespace conbe::rt {

enum class Qos { Pipeline, State, StateAll, Command, Diagnostics, Sensor };

[[nodiscard]] const char* to_string(Qos qos);

}  // namespace conbe::rt
