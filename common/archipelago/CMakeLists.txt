# usv_archipelago: procedural archipelago charts (seeded noise islands, channels, bays,
# rocks) for training on unlimited variety, and the YAML block that configures them.
add_library(usv_archipelago STATIC src/archipelago.cpp)
target_include_directories(usv_archipelago PUBLIC include)
target_link_libraries(usv_archipelago PUBLIC usv_core usv_config)
# The same seed must give the same chart from every build: no fused multiply-adds, whose
# rounding differs from a multiply and an add (the AVX2 build would contract them).
target_compile_options(usv_archipelago PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
set_target_properties(usv_archipelago PROPERTIES POSITION_INDEPENDENT_CODE ON)
