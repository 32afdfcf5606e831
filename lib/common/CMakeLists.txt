# skill::common — the error type for user input, the JSON file reader every file format uses, atomic writes.
# The one library below dmp, bt, bls and sim; it knows nothing of them.
skill_add_library(NAME common DEPS nlohmann_json::nlohmann_json Eigen3::Eigen PRIVATE_DEPS ZLIB::ZLIB)
# random.cpp promises the same bits on every target: no fused multiply-adds (GCC contracts by default
# wherever the target has FMA, e.g. aarch64).
set_source_files_properties(src/random.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
