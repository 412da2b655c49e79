// despin-console's command line (README.md): flags, the stop signals, the poll loop.
#pragma once

namespace despin::console {
int console_main(int argc, char** argv);
}
