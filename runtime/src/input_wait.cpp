// The keyboard-wait hook (input_wait.hpp).
#include "input_wait.hpp"

namespace pas::detail {

namespace {
InputWaitHook &hook() {
  static InputWaitHook h = nullptr;
  return h;
}
} // namespace

void set_input_wait_hook(InputWaitHook h) { hook() = h; }

void notify_input_wait() {
  if (InputWaitHook h = hook())
    h();
}

} // namespace pas::detail
