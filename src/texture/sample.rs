//! Texture sampling (GL 1.5 sections 3.8.7-3.8.9): wrap modes, level of detail, filters.
