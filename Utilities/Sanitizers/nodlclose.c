/* SPDX-License-Identifier: BSD-3-Clause */
/* Preloaded into the sanitizer run of the Rendering tests (Utilities/ci-sanitizers.sh): keeps
   every dlopen'ed library mapped until exit. Mesa's DRI driver is dlclose'd when the GL
   context goes, and LeakSanitizer then prints the leaks of its allocations (made through
   libraries without frame pointers) as "<unknown module>" frames or, once other libraries
   are mapped at the freed addresses, as frames of whatever library is there (this project's
   among them). With the driver kept, Mesa's allocations stay reachable from its globals and
   only real leaks are reported, named by their modules. */
int dlclose(void* handle)
{
  (void)handle;
  return 0;
}
