# libFuzzer targets, one per input format (configured with -DUSV_FUZZ=ON and clang; run with
# tools/fuzz.sh TARGET MINUTES). Seed corpora live in fuzz/corpus/TARGET.
function(usv_fuzz_target name)
  add_executable(${name} ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

add_subdirectory(bag)
add_subdirectory(inputs)
