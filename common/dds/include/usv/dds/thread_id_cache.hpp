#pragma once
// The per-thread id cache that replaces Fast DDS's WriterProxy::get_thread_id() (a gettid
// system call per call in Debian's assert-enabled build); see src/fastdds_thread_id_cache.cpp.
// Built only where USV_HAS_FASTDDS_THREAD_ID_CACHE is defined.

namespace usv::dds {

// The calling thread's kernel id (gettid), asked of the kernel once per thread (and again in a
// forked child).
int cached_thread_id();

// False when USV_FASTDDS_THREAD_ID_CACHE=0 was in the environment at start-up: Fast DDS's
// function then makes the system call every time, as the library's own does.
bool thread_id_cache_enabled();

}  // namespace usv::dds
