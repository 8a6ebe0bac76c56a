# Sanitizer builds; every target in the build (navbox code, tests and
# benchmarks alike) is compiled and linked with them. Included before any
# add_subdirectory(), so the options reach all targets.
#
# NAVBOX_SANITIZE=ON: AddressSanitizer and UndefinedBehaviorSanitizer.
# Undefined behaviour aborts the run instead of printing and carrying on, so
# ctest reports it as a failure.
#
# NAVBOX_SANITIZE_THREAD=ON: ThreadSanitizer, for the lock-free rings, the
# seqlocks and the threads of the RT process. Its threads need stacks of at
# least 1 MiB (hal/linux/posix_rt_thread.cpp raises smaller ones under it);
# races inside the uninstrumented Cyclone DDS library are suppressed by
# tests/tsan.supp (TSAN_OPTIONS=suppressions=...).

if(NAVBOX_SANITIZE AND NAVBOX_SANITIZE_THREAD)
  message(FATAL_ERROR "NAVBOX_SANITIZE and NAVBOX_SANITIZE_THREAD exclude each other: configure two builds")
endif()
if(NAVBOX_SANITIZE)
  set(navbox_sanitizer_flags
      -fsanitize=address,undefined
      -fno-omit-frame-pointer
      -fno-sanitize-recover=undefined)
  add_compile_options(${navbox_sanitizer_flags})
  add_link_options(-fsanitize=address,undefined)
  message(STATUS "navbox: building with AddressSanitizer and UndefinedBehaviorSanitizer")
endif()
if(NAVBOX_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
  message(STATUS "navbox: building with ThreadSanitizer")
endif()
