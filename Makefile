# mgc - MotionGenesis-language compiler.  One non-recursive Makefile.
#   make          build ./mgc and runtime/libmgrt.a
#   make demo     set up, then compile and run inputs/orbit.mg
#   make test     set up, then run every test (summary line "N passed, M failed")
#   make install PREFIX=/usr/local

PREFIX   ?= /usr/local
CC       ?= cc
CFLAGS   ?= -O2 -g
WARN      = -std=c11 -D_DEFAULT_SOURCE -Wall -Wextra -Werror -Wswitch-enum
GENWARN   = -std=c11 -D_DEFAULT_SOURCE -Wno-unused-function -Wno-sign-compare
INC       = -Ibase -Iparser -Isym -Iunits -Imech -Ieval -Icodegen -Iruntime -Ibuild
SUNLIBS   = -lsundials_cvode -lsundials_nvecserial -lm
DEPS      = flex bison libsundials-dev libgmp-dev gnuplot-nox
B         = build

MGC_SRC   = $(wildcard base/*.c parser/*.c sym/*.c units/*.c mech/*.c eval/*.c codegen/*.c) main.c
MGC_OBJ   = $(patsubst %.c,$(B)/%.o,$(MGC_SRC)) $(B)/lexer.o $(B)/grammar.o
RT_SRC    = $(wildcard runtime/*.c) units/units.c
RT_OBJ    = $(patsubst %.c,$(B)/rt/%.o,$(RT_SRC))

all: mgc $(B)/libmgrt.a

.PHONY: all deps demo test install clean asan valgrind bench
# installs missing Debian packages as root, or names the apt-get line
deps:
	@sh tools/deps.sh $(DEPS)

$(B)/grammar.c $(B)/grammar.h: parser/grammar.y
	@mkdir -p $(B)
	bison -Wall -Werror --defines=$(B)/grammar.h -o $(B)/grammar.c $<
$(B)/lexer.c $(B)/lexer.h: parser/lexer.l
	@mkdir -p $(B)
	flex --header-file=$(B)/lexer.h -o $(B)/lexer.c $<
$(B)/lexer.o: $(B)/lexer.c $(B)/grammar.h
	$(CC) $(CFLAGS) $(GENWARN) $(INC) -c -o $@ $<
$(B)/grammar.o: $(B)/grammar.c $(B)/lexer.h
	$(CC) $(CFLAGS) $(GENWARN) $(INC) -c -o $@ $<
$(B)/%.o: %.c $(B)/grammar.h $(B)/lexer.h
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(WARN) $(INC) -MMD -MP -c -o $@ $<
$(B)/rt/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(WARN) $(INC) -MMD -MP -c -o $@ $<

mgc: $(MGC_OBJ)
	$(CC) $(CFLAGS) -o $@ $(MGC_OBJ) -lgmp -lm

$(B)/libmgrt.a: $(RT_OBJ)
	rm -f $@ && ar rcs $@ $(RT_OBJ)

-include $(wildcard $(B)/*.d $(B)/*/*.d $(B)/rt/*/*.d)

demo: deps all
	cd $(B) && ../mgc ../inputs/orbit.mg && ./orbit

test: deps all unit-tests
	@sh tests/run.sh

install: all
	install -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/lib $(DESTDIR)$(PREFIX)/include
	install -m 755 mgc $(DESTDIR)$(PREFIX)/bin/mgc
	install -m 644 $(B)/libmgrt.a $(DESTDIR)$(PREFIX)/lib/libmgrt.a
	install -m 644 runtime/mgrt.h $(DESTDIR)$(PREFIX)/include/mgrt.h

clean:
	rm -rf $(B) mgc

# unit tests: tests/unit/test_NAME.c -> build/tests/test_NAME, linked with the compiler's
# objects (less main.o), libmgrt and CVODE
LIB_OBJ   = $(filter-out $(B)/main.o,$(MGC_OBJ))
UNIT_SRC  = $(wildcard tests/unit/test_*.c)
UNIT_BIN  = $(patsubst tests/unit/%.c,$(B)/tests/%,$(UNIT_SRC))
$(B)/tests/%: tests/unit/%.c $(LIB_OBJ) $(B)/libmgrt.a
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(WARN) $(INC) -o $@ $< $(LIB_OBJ) $(B)/libmgrt.a $(SUNLIBS) -lgmp
unit-tests: $(UNIT_BIN)
.PHONY: unit-tests

# generated/NAME.c: the C that mgc emits for inputs/*.mg (kept current by tests/e2e/golden.sh)
GOLDEN = orbit
generated: mgc
	@for g in $(GOLDEN); do (cd generated && ../mgc --no-build ../inputs/$$g.mg) || exit 1; done
.PHONY: generated
