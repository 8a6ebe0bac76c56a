# navbox_target_defaults(<target>)
#
# Gives a navbox target the project's language level and warning set.
#
# * Compiled targets (executables, static/shared/object libraries): the flags
#   are PRIVATE, so they check the target's own sources and do not leak to
#   consumers (each navbox target calls this function itself).
# * INTERFACE (header-only) libraries: the flags are INTERFACE, so the headers
#   are checked in every translation unit that includes them. Consumers outside
#   navbox that link such a target inherit the warnings as well.
#
# The warning set is strict but quiet on Eigen 3.4 headers: Eigen3::Eigen is an
# IMPORTED target, so CMake already adds its include directory with -isystem.
# -Wconversion, -Wsign-conversion, -Wdouble-promotion and -Wuseless-cast are
# left out on purpose: Eigen's index and scalar types make them fire on almost
# every expression in numeric code. -Wmissing-field-initializers (from -Wextra)
# is turned off: GCC 12 fires it on C++20 designated initializers that leave
# members to their default member initializers (`Options{.rate_hz = 100}`),
# which is the intended way to fill an options struct.
#
# With NAVBOX_WERROR=ON every warning is an error.

set(NAVBOX_WARNING_FLAGS
    -Wall
    -Wextra
    -Wpedantic
    -Wshadow
    -Wnon-virtual-dtor
    -Wold-style-cast
    -Wcast-align
    -Woverloaded-virtual
    -Wmisleading-indentation
    -Wduplicated-cond
    -Wduplicated-branches
    -Wlogical-op
    -Wimplicit-fallthrough
    -Wformat=2
    -Wredundant-decls
    -Wno-missing-field-initializers
    # GCC 12 at -O3 reports a false -Wrestrict inside libstdc++'s std::string
    # operator+ (GCC bug 105329); the reports build CSV column names that way.
    -Wno-restrict)

function(navbox_target_defaults target)
  if(NOT TARGET ${target})
    message(FATAL_ERROR "navbox_target_defaults: '${target}' is not a target")
  endif()

  get_target_property(target_type ${target} TYPE)
  if(target_type STREQUAL "INTERFACE_LIBRARY")
    set(scope INTERFACE)
  else()
    set(scope PRIVATE)
  endif()

  target_compile_features(${target} ${scope} cxx_std_20)
  set(flags ${NAVBOX_WARNING_FLAGS})
  if(NAVBOX_WERROR)
    list(APPEND flags -Werror)
  endif()
  target_compile_options(${target} ${scope} $<$<COMPILE_LANGUAGE:CXX>:${flags}>)
endfunction()
