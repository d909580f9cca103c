//! softgl's own C API (see include/softgl.h).
