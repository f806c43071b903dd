// The sanitizer options of the sanitizer build's programs (the CPU-side
// tests, the vkrt command they start, the fuzz targets), compiled in so that
// they hold however a program is started (ctest, a test, by hand); the
// environment's ASAN_OPTIONS, UBSAN_OPTIONS and LSAN_OPTIONS still override
// them. Added to those targets by tests/sanitize/CMakeLists.txt.

// Leaks are errors. Full stacks on malloc (slower) so that the suppressions
// below can match frames inside libraries built without frame pointers.
extern "C" const char* __asan_default_options() {
  return "detect_leaks=1:fast_unwind_on_malloc=0:strict_string_checks=1:detect_stack_use_after_return=1:"
         "check_initialization_order=1";
}

// Any undefined behaviour ends the program with its stack (the build also
// has -fno-sanitize-recover=undefined).
extern "C" const char* __ubsan_default_options() { return "print_stacktrace=1:halt_on_error=1"; }

// Only leaks inside libraries vkrt does not own, where vkrt holds no pointer
// it could free:
//   tinyexr 1.0.1 (Debian's libtinyexr): LoadEXR, when a chunk fails to
//   decode, frees its image with num_channels still 0, so the channel planes
//   it allocated (at most the image-size limit's worth) are lost inside it.
//   read_exr_channels avoids it by calling LoadEXRImageFromFile itself
//   (host/image/exr.cpp); read_exr's LoadEXR cannot.
extern "C" const char* __lsan_default_suppressions() { return "leak:LoadEXRWithLayer\n"; }
