// Test shim (LD_PRELOAD) for thumbnail.timeout_during_write: rename() of a PNG temporary (".NAME.png.XXXXXX",
// complete and about to replace NAME.png) first creates the file named by QUATVIEW_TEST_RENAME_MARK, so
// the test knows the write was under way, then waits 60 s, so the thumbnailer's watchdog ends the process
// in the middle of the write.
#define _GNU_SOURCE
#include <dlfcn.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int rename(const char* from, const char* to) {
  int (*real)(const char*, const char*) = (int (*)(const char*, const char*))dlsym(RTLD_NEXT, "rename");
  const char* mark = getenv("QUATVIEW_TEST_RENAME_MARK");
  if (mark && strstr(from, ".png.")) {
    const int fd = open(mark, O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (fd >= 0) close(fd);
    sleep(60);
  }
  return real(from, to);
}
