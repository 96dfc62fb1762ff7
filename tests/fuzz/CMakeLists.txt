# libFuzzer targets for every notation parser and every document a person hands in (opt-in: -DSIGNWRIGHT_FUZZ=ON with clang). Each runs
# a parser on arbitrary bytes and checks that a rejected input gets a reason and a position inside
# it and that an accepted one writes out and reads back the same. scripts/fuzz.sh builds and runs
# them for a bounded time (CI: .ci/run); corpus/ holds the seeds (the specifications' examples).
option(SIGNWRIGHT_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
if(NOT SIGNWRIGHT_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SIGNWRIGHT_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++): libFuzzer is part of it")
endif()

function(signwright_add_fuzzer name library)
  if(NOT TARGET ${library})
    return()
  endif()
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_link_libraries(${name} PRIVATE ${library})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  signwright_warnings(${name})
endfunction()

signwright_add_fuzzer(fuzz_fsw signwright_notation_signwriting)
signwright_add_fuzzer(fuzz_hamnosys signwright_notation_hamnosys)
signwright_add_fuzzer(fuzz_sigml signwright_notation_hamnosys)
signwright_add_fuzzer(fuzz_stokoe signwright_notation_stokoe)
# The documents a person hands in (structured inputs: fuzz_generate.hpp) and the glove codecs.
signwright_add_fuzzer(fuzz_posture signwright_kernel)
signwright_add_fuzzer(fuzz_gesture signwright_kernel)
signwright_add_fuzzer(fuzz_sign signwright_kernel)
signwright_add_fuzzer(fuzz_text signwright_kernel)
signwright_add_fuzzer(fuzz_lexicon signwright_lexicon)
signwright_add_fuzzer(fuzz_devices signwright_devices)
