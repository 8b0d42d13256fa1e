// Linked into every executable of a sanitizer build (ACYCLIC_SANITIZE): LeakSanitizer's
// built-in suppressions, so that `ctest` and the CLI need no LSAN_OPTIONS.
//
// urdfdom 3.0's parseURDF leaks the partly built model (links and joints that own each other
// through shared_ptr) when it rejects a URDF, e.g. one with a joint loop (tests/data/bad/
// joint_loop.urdf, found again by fuzz/fuzz_urdf). The leak is inside the Debian library, a
// few hundred bytes per rejected file. assimp 5.2 leaks two objects (about 2.5 kB) when it
// rejects a broken mesh file (tests/data/bad/broken_mesh.stl). acyclic's own allocations are
// still checked.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:liburdfdom_model.so\nleak:urdf::parseURDF\nleak:libassimp.so\n";
}

// Without the "Suppressions used" table on stderr: the CLI's bad-input errors stay one line.
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }
