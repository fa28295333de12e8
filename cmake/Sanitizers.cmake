# Instrumented builds of the project's own targets (never the system
# libraries they link): included before any target is declared, so every
# library, plugin, program and test of the tree gets the same flags (a
# plugin must agree with the core that loads it). docs/reliability.md.
set(_ladderflow_sanitize_flags -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)

# Eigen stops trusting malloc's 16-byte alignment when it sees AddressSanitizer
# and then frees with an offset it stored before each block; PCL's
# libraries, built without it, allocate the same point vectors without one,
# and every cloud freed across the boundary is a "heap-buffer-overflow".
# glibc's malloc and ASan's both align to 16 bytes, as Eigen needs here.
macro(_ladderflow_sanitize_eigen)
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endmacro()

if(LADDERFLOW_SANITIZE)
  _ladderflow_sanitize_eigen()
  add_compile_options(${_ladderflow_sanitize_flags})
  add_link_options(${_ladderflow_sanitize_flags})
endif()

if(LADDERFLOW_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LADDERFLOW_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14")
  endif()
  # Coverage feedback for libFuzzer in every project target; the fuzz
  # executables add libFuzzer itself (fuzz/CMakeLists.txt).
  _ladderflow_sanitize_eigen()
  add_compile_options(-fsanitize=fuzzer-no-link ${_ladderflow_sanitize_flags})
  add_link_options(${_ladderflow_sanitize_flags})
endif()
