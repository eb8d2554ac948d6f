// LeakSanitizer's defaults for gpu_test in sanitizer builds (LSAN_OPTIONS in the environment
// still adds to them, e.g. the suppressions file): no scan of the threads' dynamic TLS. Scanning
// it crashes LeakSanitizer's tracer at exit ("Tracer caught signal 11"), now and then, once
// Mesa's dlopened llvmpipe driver has dynamic TLS — as in `lightlab render --renderer gpu`
// (tests/cli/render_cli_test.cpp, skipDynamicTlsScan). Without that scan gpu_test reports no
// leak (its 118 tests). Outside sanitizer builds nothing calls this.
extern "C" const char* __lsan_default_options();
extern "C" const char* __lsan_default_options() {
  return "use_tls=0";
}
