// flowcenterline-tetgen: runs TetGen's tetrahedralize() on the piecewise
// linear complex in INPUT and writes the mesh, or TetGen's error code, to
// OUTPUT (TetGenExchange.h). MeshLumen starts it so that a TetGen crash ends
// this process, not the program the user works in (TetGenRunner.h).
//
//   flowcenterline-tetgen INPUT OUTPUT
//
// Exit status: 0 when OUTPUT was written (also when TetGen reported an
// error: the status is in the file), 2 when INPUT could not be read or
// OUTPUT not written, 3 when memory ran out outside TetGen. With FLOWCENTERLINE_TETGEN_TEST_CRASH=1 in the
// environment it crashes (SIGSEGV) before meshing, so that tests can show
// what the caller does then.
#include "TetGenExchange.h"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <new>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
  if (argc != 3)
  {
    std::fprintf(stderr, "usage: flowcenterline-tetgen INPUT OUTPUT (started by flowcenterline, not by hand)\n");
    return 1;
  }
  try
  {
    tetgenio in, out;
    const std::string switches = fc::ReadTetGenInput(argv[1], in);
    // Tests: "1" crashes every run, "keep" only a run that must keep the
    // surface as it is (-Y), as TetGen 1.5 does on some decimated surfaces.
    const char* crash = std::getenv("FLOWCENTERLINE_TETGEN_TEST_CRASH");
    if (crash && (std::strcmp(crash, "1") == 0 || (std::strcmp(crash, "keep") == 0 && switches.find('Y') != std::string::npos)))
    {
      std::raise(SIGSEGV);
      std::abort(); // should SIGSEGV be caught or ignored
    }
    int status = 0;
    std::vector<char> buffer(switches.begin(), switches.end());
    buffer.push_back('\0');
    try
    {
      tetrahedralize(buffer.data(), &in, &out);
    }
    catch (int code)
    {
      status = code == 0 ? 2 : code;
    }
    catch (const std::bad_alloc&)
    {
      status = 1; // TetGen's own code for out of memory
    }
    if (status != 0)
    {
      out.deinitialize();
      out.initialize();
    }
    fc::WriteTetGenOutput(argv[2], status, out);
    return 0;
  }
  catch (const std::bad_alloc&)
  {
    std::fprintf(stderr, "flowcenterline-tetgen: out of memory\n");
    return 3;
  }
  catch (const std::exception& error)
  {
    std::fprintf(stderr, "flowcenterline-tetgen: %s\n", error.what());
    return 2;
  }
}
