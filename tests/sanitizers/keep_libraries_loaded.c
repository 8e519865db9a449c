/* Preloaded by ./run test --sanitize (LD_PRELOAD), never linked into anything.
 *
 * Mesa's GLX unloads its driver (swrast_dri.so) with dlclose when a display
 * closes, before LeakSanitizer looks at the heap at exit. The driver keeps a
 * few small allocations for the life of the process; once it is unloaded their
 * stacks show only "<unknown module>", which no suppression can name, so every
 * rendering test failed with 112 bytes "leaked" by nobody. Keeping every
 * library loaded lets LeakSanitizer name the module, and lsan.supp's Mesa
 * entries then apply as for every other Mesa allocation. */
int dlclose(void* handle) {
  (void)handle;
  return 0;
}
