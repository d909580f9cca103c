# A project that uses an installed softgl the way a user's would: find_package(softgl), then
# the imported targets. tests/install.rs configures it with -DCMAKE_PREFIX_PATH=<prefix> and
# -DSOFTGL_EXAMPLES=<repo>/c_examples, builds it and runs the programs headless.
cmake_minimum_required(VERSION 3.13)
project(softgl_install_test C)

find_package(softgl 0.1 REQUIRED)
message(STATUS "softgl ${softgl_VERSION}: ${softgl_INCLUDE_DIRS}")

# The lecture program, unchanged (#include <gl/glut.h>, void main), against GLUT.
add_executable(four_spheres "${SOFTGL_EXAMPLES}/four_spheres.c")
target_link_libraries(four_spheres PRIVATE softgl::GLUT)

# No GLUT, no OSMesa: GL (and softgl's offscreen context) only.
add_executable(gl_only gl_only.c)
target_link_libraries(gl_only PRIVATE softgl::GL)
