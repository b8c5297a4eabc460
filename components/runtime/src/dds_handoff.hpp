#pragma once
// Objects the runtime builds on one thread and Fast DDS calls on its own (the listeners). The
// hand-over is ordered by Fast DDS's synchronisation, which ThreadSanitizer cannot see in the
// uninstrumented libfastrtps: without these marks TSan reports the listener's first use on a Fast
// DDS thread as racing with its construction (issue 13, the integration tests' first TSan run:
// GraphInfoListener::on_data_available against make_unique<GraphInfoListener>). The builder marks
// the object handed over once it is complete; every callback marks it received before touching it.
// Without -fsanitize=thread both are nothing.

#if defined(__SANITIZE_THREAD__)
extern "C" void __tsan_acquire(void* addr);
extern "C" void __tsan_release(void* addr);
#endif

namespace conbe::rt::detail {

/// `object` is complete and about to be given to Fast DDS.
inline void handed_to_dds([[maybe_unused]] void* object) {
#if defined(__SANITIZE_THREAD__)
  __tsan_release(object);
#endif
}

/// Fast DDS calls into `object` (at the start of each callback).
inline void called_by_dds([[maybe_unused]] void* object) {
#if defined(__SANITIZE_THREAD__)
  __tsan_acquire(object);
#endif
}

}  // namespace conbe::rt::detail
