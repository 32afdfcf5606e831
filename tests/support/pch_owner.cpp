// Deliberately empty: the target skill_test_pch compiles this file only to own the tests' precompiled
// header (cmake/SkillPch.cmake), which every test binary reuses.
