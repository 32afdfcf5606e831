# libFuzzer targets, in their own build tree (scripts/fuzz: clang, -DSKILL_FUZZ=ON, which compiles the
# libraries with -fsanitize=fuzzer-no-link,address,undefined and builds nothing but them and these).
# scripts/fuzz runs each for a fixed budget on a corpus seeded from the shipped files; any finding fails it.
set(fuzz_targets fuzz_json_specs fuzz_set_override fuzz_experiment fuzz_bt_xml fuzz_bt_script fuzz_demo_csv
                 fuzz_skill_file fuzz_bls_model)
set(fuzz_libs_fuzz_json_specs skill::tasks)
set(fuzz_libs_fuzz_set_override skill::sim)
set(fuzz_libs_fuzz_experiment skill::tasks)
set(fuzz_libs_fuzz_bt_xml skill::tasks)
set(fuzz_libs_fuzz_bt_script skill::bt)
set(fuzz_libs_fuzz_demo_csv skill::dmp)
set(fuzz_libs_fuzz_skill_file skill::dmp)
set(fuzz_libs_fuzz_bls_model skill::bls)
foreach(target IN LISTS fuzz_targets)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE ${fuzz_libs_${target}} skill::common)
  target_compile_definitions(${target} PRIVATE SKILL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  skill_set_warnings(${target})
endforeach()
# The seed corpus of fuzz_bls_model (no model file is shipped): models fitted and saved by the library.
add_executable(make_bls_seeds make_bls_seeds.cpp)
target_link_libraries(make_bls_seeds PRIVATE skill::bls)
skill_set_warnings(make_bls_seeds)
add_custom_target(fuzzers DEPENDS ${fuzz_targets} make_bls_seeds)
