// Fontconfig (loaded by cairo's text) keeps its configuration for the life of the process; under
// LeakSanitizer that shows as a leak at exit in every program that draws text. Suppress only that.
#if defined(__SANITIZE_ADDRESS__)
extern "C" const char* __lsan_default_suppressions();
extern "C" const char* __lsan_default_suppressions() { return "leak:libfontconfig.so\n"; }
#endif
