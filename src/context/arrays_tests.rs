//! Vertex arrays: decoding of every type and size, the array commands' errors and state,
//! buffer objects, the client attribute stack, and drawing equal to immediate mode.
