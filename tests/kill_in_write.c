/* Preloaded into isph by cli_kill_in_write.sh: the process kills itself with SIGKILL at its
 * KILL_AT_WRITE-th call of pwrite (how HDF5 writes), before the call: a kill inside the writing
 * of a frame or of the index, at a moment a test picks. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

ssize_t pwrite(int fd, const void* buf, size_t n, off_t at) {
  static ssize_t (*real)(int, const void*, size_t, off_t) = 0;
  static long calls = 0, kill_at = -1;
  if (!real) {
    real = (ssize_t(*)(int, const void*, size_t, off_t))dlsym(RTLD_NEXT, "pwrite");
    const char* k = getenv("KILL_AT_WRITE");
    kill_at = k ? atol(k) : -1;
  }
  if (++calls == kill_at) raise(SIGKILL);
  return real(fd, buf, n, at);
}
