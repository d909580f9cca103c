//! Texture environments (GL 1.5 section 3.8.13, GL 1.3 combine, GL 1.4 crossbar).
