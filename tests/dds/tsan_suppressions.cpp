// ThreadSanitizer reports races inside Cyclone DDS (libddsc is not instrumented: its
// own atomics and lock-free queues are invisible to TSan). Suppress reports whose stacks
// run through libddsc; snbv's code is still checked (the same rule as tsan.supp, which the
// tsan test preset passes to every process). Only TSan calls this hook; link it
// into every test binary that runs a DDS participant (the service's TSan run too).
extern "C" const char* __tsan_default_suppressions();
extern "C" const char* __tsan_default_suppressions() {
  return "race:libddsc.so\n";
}
