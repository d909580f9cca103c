# make install PREFIX=...     builds (cargo build --release, if out of date) and installs softgl
# make uninstall PREFIX=...   removes exactly what that install put there
# DESTDIR=... stages the install for a package; NO_BUILD=1 never runs cargo.
# Everything is done by scripts/install.sh (see its opening comment for the layout).

PREFIX ?= /usr/local
NO_BUILD ?=

.PHONY: all build install uninstall

all: build

build:
	cargo build --release --lib

install:
	scripts/install.sh $(if $(NO_BUILD),--no-build) "$(PREFIX)"

uninstall:
	scripts/install.sh --uninstall "$(PREFIX)"
