// The hook through which a unit outside the core runtime learns that the program is about to
// wait for the keyboard: ReadKey (Crt) and every Read or Readln of the standard input call
// notify_input_wait() first. The Graph unit installs it at InitGraph to save or show the
// picture the user looks at while the program waits (runtime/src/graph/output.cpp); a
// program without Graph has no hook and links nothing of Graph.
#pragma once

namespace pas::detail {

using InputWaitHook = void (*)();
void set_input_wait_hook(InputWaitHook hook);
void notify_input_wait();

} // namespace pas::detail
