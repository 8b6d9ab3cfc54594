// The Graph unit's window (window.hpp): SDL2 through dlopen and a few of its functions,
// declared here with the C signatures of SDL 2's stable ABI. One thread owns every SDL call:
// it opens the window, then redraws it from the Device's visible page (taken under the
// Device's lock, never waiting for it) at most every 15 ms when something changed, and
// handles the window's events. Closing the window hides the picture; the program goes on.
#include "window.hpp"

#include <dlfcn.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <future>
#include <mutex>
#include <string>
#include <type_traits>
#include <thread>
#include <vector>

#include "device.hpp"

namespace graph::detail {

namespace {

// SDL 2's constants (SDL.h, SDL_video.h, SDL_pixels.h, SDL_render.h, SDL_events.h).
constexpr std::uint32_t kInitVideo = 0x20;
constexpr int kWindowPosCentered = 0x2FFF0000;
constexpr std::uint32_t kWindowShown = 0x4, kWindowResizable = 0x20;
constexpr std::uint32_t kPixelFormatArgb8888 = 0x16362004;
constexpr int kTextureAccessStreaming = 1;
constexpr std::uint32_t kEventQuit = 0x100, kEventWindow = 0x200;
constexpr std::uint8_t kWindowEventClose = 14;

struct Sdl {
  void *lib = nullptr;
  int (*Init)(std::uint32_t) = nullptr;
  void (*Quit)() = nullptr;
  const char *(*GetError)() = nullptr;
  int (*SetHint)(const char *, const char *) = nullptr;
  void *(*CreateWindow)(const char *, int, int, int, int, std::uint32_t) = nullptr;
  void (*DestroyWindow)(void *) = nullptr;
  void *(*CreateRenderer)(void *, int, std::uint32_t) = nullptr;
  void (*DestroyRenderer)(void *) = nullptr;
  void *(*CreateTexture)(void *, std::uint32_t, int, int, int) = nullptr;
  void (*DestroyTexture)(void *) = nullptr;
  int (*UpdateTexture)(void *, const void *, const void *, int) = nullptr;
  int (*RenderClear)(void *) = nullptr;
  int (*RenderCopy)(void *, void *, const void *, const void *) = nullptr;
  void (*RenderPresent)(void *) = nullptr;
  int (*PollEvent)(void *) = nullptr;

  bool load(std::string &error) {
    lib = dlopen("libSDL2-2.0.so.0", RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
      error = "the SDL2 library (libSDL2-2.0.so.0, Debian package libsdl2-2.0-0) is not there";
      return false;
    }
    bool ok = true;
    auto get = [&](auto &fn, const char *name) {
      fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(dlsym(lib, name));
      ok = ok && fn;
    };
    get(Init, "SDL_Init");
    get(Quit, "SDL_Quit");
    get(GetError, "SDL_GetError");
    get(SetHint, "SDL_SetHint");
    get(CreateWindow, "SDL_CreateWindow");
    get(DestroyWindow, "SDL_DestroyWindow");
    get(CreateRenderer, "SDL_CreateRenderer");
    get(DestroyRenderer, "SDL_DestroyRenderer");
    get(CreateTexture, "SDL_CreateTexture");
    get(DestroyTexture, "SDL_DestroyTexture");
    get(UpdateTexture, "SDL_UpdateTexture");
    get(RenderClear, "SDL_RenderClear");
    get(RenderCopy, "SDL_RenderCopy");
    get(RenderPresent, "SDL_RenderPresent");
    get(PollEvent, "SDL_PollEvent");
    if (!ok)
      error = "the SDL2 library lacks a function the window needs";
    return ok;
  }
};

class SdlWindow final : public Window {
public:
  SdlWindow(Device &device, std::string title, int w, int h)
      : device_(device), title_(std::move(title)), w_(w), h_(h) {}
  ~SdlWindow() override {
    stop_ = true;
    if (thread_.joinable())
      thread_.join();
  }

  bool start(std::string &error) {
    std::promise<std::string> opened;
    std::future<std::string> result = opened.get_future();
    thread_ = std::thread([this, &opened] { run(opened); });
    error = result.get();
    if (!error.empty()) {
      thread_.join();
      return false;
    }
    return true;
  }

  void refresh() override { wanted_ = true; }

private:
  void run(std::promise<std::string> &opened) {
    Sdl sdl;
    std::string error;
    if (!sdl.load(error)) {
      opened.set_value(error);
      return;
    }
    // Ctrl-C stays the program's (no SDL_QUIT for SIGINT)
    sdl.SetHint("SDL_NO_SIGNAL_HANDLERS", "1");
    const int w = w_, h = h_;
    void *window = nullptr, *renderer = nullptr, *texture = nullptr;
    if (sdl.Init(kInitVideo) == 0) {
      // a 4:3 window, as a monitor of the time showed every mode
      const int ww = w < 640 ? 640 : w, wh = ww * 3 / 4;
      window = sdl.CreateWindow(title_.c_str(), kWindowPosCentered, kWindowPosCentered, ww, wh,
                                kWindowShown | kWindowResizable);
      if (window)
        renderer = sdl.CreateRenderer(window, -1, 0);
      if (renderer)
        texture =
            sdl.CreateTexture(renderer, kPixelFormatArgb8888, kTextureAccessStreaming, w, h);
    }
    if (!texture) {
      error = std::string("no window: ") + sdl.GetError();
      if (renderer)
        sdl.DestroyRenderer(renderer);
      if (window)
        sdl.DestroyWindow(window);
      sdl.Quit();
      opened.set_value(error);
      return;
    }
    opened.set_value({});
    std::vector<std::uint32_t> argb(static_cast<std::size_t>(w) * h);
    std::uint64_t shown = ~0ull;
    bool open = true;
    alignas(8) unsigned char event[64];
    while (!stop_) {
      while (open && sdl.PollEvent(event)) {
        std::uint32_t type = 0;
        std::memcpy(&type, event, sizeof type);
        if (type == kEventQuit || (type == kEventWindow && event[12] == kWindowEventClose)) {
          sdl.DestroyTexture(texture);
          sdl.DestroyRenderer(renderer);
          sdl.DestroyWindow(window);
          open = false;
        }
      }
      if (open) {
        std::unique_lock<std::mutex> g(device_.lock(), std::try_to_lock);
        if (g.owns_lock() && device_.initialised() &&
            (device_.generation() != shown || wanted_)) {
          const Frame f = device_.frame();
          shown = device_.generation();
          wanted_ = false;
          g.unlock();
          if (f.width == w && f.height == h) {
            for (std::size_t i = 0; i < argb.size(); ++i) {
              const Rgb &c = f.colors[f.pixels[i]];
              argb[i] = 0xFF000000u | c.r << 16 | c.g << 8 | c.b;
            }
            sdl.UpdateTexture(texture, nullptr, argb.data(), w * 4);
            sdl.RenderClear(renderer);
            sdl.RenderCopy(renderer, texture, nullptr, nullptr);
            sdl.RenderPresent(renderer);
          }
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(15));
    }
    if (open) {
      sdl.DestroyTexture(texture);
      sdl.DestroyRenderer(renderer);
      sdl.DestroyWindow(window);
    }
    sdl.Quit();
    // the library stays loaded: SDL and the libraries it loads keep state past SDL_Quit
  }

  Device &device_;
  std::string title_;
  int w_, h_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> wanted_{false};
};

} // namespace

std::unique_ptr<Window> Window::Open(Device &device, const std::string &title, int width,
                                     int height, std::string &error) {
  const char *x = std::getenv("DISPLAY"), *wl = std::getenv("WAYLAND_DISPLAY");
  if (!(x && *x) && !(wl && *wl)) {
    error = "no display (neither DISPLAY nor WAYLAND_DISPLAY is set)";
    return nullptr;
  }
  auto w = std::make_unique<SdlWindow>(device, title, width, height);
  if (!w->start(error))
    return nullptr;
  return w;
}

} // namespace graph::detail
