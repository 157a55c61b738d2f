// Linked into every program of the sanitizer build (RUBICON_SANITIZE; .ci/sanitize): a dlclose()
// that leaves the library loaded. LeakSanitizer looks for leaks at exit and names each by the
// library whose code allocated it, which is how .ci/sanitize.supp suppresses Mesa's own leaks; a
// library unloaded before exit shows as "<unknown module>" and cannot be told apart from anything
// else. Mesa's EGL unloads its driver (swrast_dri.so) in eglTerminate, which the renderer calls
// when its last context goes, and two 56-byte blocks the driver allocated are never freed
// (docs/reliability.md, "Sanitizers"). Keeping libraries loaded until exit changes nothing else
// that rubicon or its tests can see. The linker exports this definition (--export-dynamic-symbol)
// so that it takes the place of libc's for the libraries that are loaded later, too.
extern "C" int dlclose(void* handle);

extern "C" int dlclose(void* handle) {
    (void)handle;
    return 0;
}
