# Project-wide warning and sanitizer flags, applied per target through skill_set_warnings().
function(skill_set_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
    -Woverloaded-virtual -Wimplicit-fallthrough -Wformat=2)
  if(SKILL_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  # GCC's -Wmaybe-uninitialized is unreliable under -fsanitize=address (its manual says so): the
  # instrumentation hides initialisations from the flow analysis, and libstdc++'s own <regex> then warns.
  # Keep the warning, not the error, in the sanitizer tree; the release tree still fails on it.
  if(SKILL_WERROR AND SKILL_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-error=maybe-uninitialized)
  endif()
endfunction()

if(SKILL_FUZZ)
  # Coverage for libFuzzer in every library; the fuzz targets link its main (-fsanitize=fuzzer).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(SKILL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Under ASan, Eigen stops trusting malloc's 16-byte alignment and pads its heap blocks by hand
# (handmade_aligned_malloc). The system libraries built against Eigen without ASan (KDL) free their own
# matrices through whichever copy of an Eigen template the dynamic linker binds first: ours, which then
# reads a padding header that is not there (a heap-buffer-overflow inside KDL's IK solver). Keep one
# allocation scheme on both sides; glibc's and ASan's malloc both return 16-byte-aligned blocks on LP64,
# as malloc must for max_align_t.
if(SKILL_FUZZ OR SKILL_SANITIZE)
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
