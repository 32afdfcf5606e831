# Every dependency is a Debian package installed by scripts/install-deps. Nothing is downloaded.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Ceres REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(ZLIB REQUIRED)  # trial recordings (lib/tasks/src/recording): the frames, byte-shuffled and deflated

# Bullet in double precision only. Debian ships both builds side by side; mixing a float library with
# double headers (or the reverse) links or silently corrupts memory, so refuse it at configure time.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
if(NOT "-DBT_USE_DOUBLE_PRECISION" IN_LIST BULLET_CFLAGS_OTHER)
  message(FATAL_ERROR "bullet-float64 does not define BT_USE_DOUBLE_PRECISION (cflags: ${BULLET_CFLAGS_OTHER})")
endif()
foreach(lib IN LISTS BULLET_LIBRARIES)
  if(NOT lib MATCHES "-float64$")
    message(FATAL_ERROR "Bullet library '${lib}' is not the float64 build: float and double Bullet are mixed")
  endif()
endforeach()
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_INCLUDES ${BULLET_INCLUDE_DIRS})
set(CMAKE_REQUIRED_DEFINITIONS -DBT_USE_DOUBLE_PRECISION)
check_cxx_source_compiles([=[
  #include <LinearMath/btScalar.h>
  static_assert(sizeof(btScalar) == sizeof(double), "btScalar is not double");
  int main() { return 0; }
]=] SKILL_BULLET_IS_DOUBLE)
unset(CMAKE_REQUIRED_INCLUDES)
unset(CMAKE_REQUIRED_DEFINITIONS)
if(NOT SKILL_BULLET_IS_DOUBLE)
  message(FATAL_ERROR "Bullet headers do not give a double btScalar with BT_USE_DOUBLE_PRECISION")
endif()

# Robot arms: URDF parsing (urdfdom) and kinematics/dynamics (Orocos KDL). kdl_parser is not used: on
# Debian it pulls in ROS 1 (roscpp, boost, log4cxx: ~90 packages); the URDF -> KDL mapping is lib/sim's.
find_package(urdfdom QUIET)
if(NOT urdfdom_FOUND)
  message(FATAL_ERROR "urdfdom not found: install liburdfdom-dev (scripts/install-deps)")
endif()
find_package(orocos_kdl QUIET)
if(NOT orocos_kdl_FOUND)
  message(FATAL_ERROR "Orocos KDL not found: install liborocos-kdl-dev (scripts/install-deps)")
endif()
find_program(SKILL_CHECK_URDF check_urdf)
if(NOT SKILL_CHECK_URDF)
  message(FATAL_ERROR "check_urdf not found: install liburdfdom-tools (scripts/install-deps)")
endif()
# Plain library lists (absolute paths and -l names), not targets: skill_sim links them privately and the
# installed package's static skill_sim carries them as link-only items without exporting a target.
# Collision meshes of robot descriptions (STL, OBJ, DAE, ...): Assimp, as plain absolute paths too.
pkg_check_modules(ASSIMP QUIET assimp)
if(NOT ASSIMP_FOUND)
  message(FATAL_ERROR "assimp not found: install libassimp-dev (scripts/install-deps)")
endif()
set(SKILL_ROBOT_LIBRARIES ${urdfdom_LIBRARIES} ${orocos_kdl_LIBRARIES} tinyxml2::tinyxml2  # tinyxml2: <capsule>, which urdfdom lacks
    ${ASSIMP_LINK_LIBRARIES})
