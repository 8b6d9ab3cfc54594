// Native addresses as segment:offset pairs (Seg, Ofs, Ptr, CSeg, DSeg, SSeg, SPtr). The
// program's memory is laid out as TP laid it out above its PSP, in "virtual" linear
// addresses that no modelled region uses:
//   CSeg = 0F10h          code: each routine whose address is asked gets the next offset
//   DSeg = CSeg + 1000h   the executable's data (typed constants, then globals): Ofs(x) is
//                         x's distance from the data's start, so two globals share DSeg
//   SSeg = after the data the 64 KB under the stack's top (the frame of main): SPtr and the
//                         offsets of locals fall as the stack grows, as TP's SP did
//   HeapOrg = SSeg + 1000h  the C heap's first 400-odd KB as TP's normalised heap pointers
//                         (offset 0..15), up to A000h:0
// Any other address (deeper stack, large blocks the C library maps elsewhere) gets a 64 KB
// window of its own, taken from the top of the heap's range (segment 9000h, 8000h, ...), with
// the address in its middle so that its neighbours (the other fields of a record) share it.
// The pair of an address is computed the same way every time, so Ptr(Seg(x), Ofs(x)) = @x,
// distinct live addresses have distinct pairs, and a run prints the same pairs as the last.
#include "machine.hpp"

#include <roopl/rt/pcmem.hpp>

#include <cstdio>
#include <cstring>
#include <unistd.h>
#include <vector>

// The executable's data and bss (glibc, GNU ld), and its code.
extern "C" char __data_start[], _end[], __executable_start[], etext[];

namespace pas::pc {

namespace {

struct Window {
  std::uintptr_t base; // native address of offset 0
  std::uint16_t seg;
};

struct Layout {
  bool ready = false;
  std::uintptr_t data_lo = 0, data_hi = 0;
  std::uint16_t dseg = kCodeSeg + 0x1000;
  std::uintptr_t stack_top = 0;
  std::uint16_t sseg = 0;
  std::uintptr_t heap_lo = 0;
  std::uint16_t heap_org = 0;
  std::uint32_t heap_end = 0xA0000; // virtual linear end of the heap's range
  std::vector<Window> windows;      // fallback windows, by creation
  std::vector<std::uintptr_t> code; // code addresses: CSeg:(16 * (index + 1))
  std::uint16_t prefix_seg = kPspSeg;
};

/// Where the C heap (the program break's arena) starts: its line in /proc/self/maps, or the
/// break itself before the first allocation.
std::uintptr_t heap_start() {
  std::uintptr_t lo = reinterpret_cast<std::uintptr_t>(sbrk(0));
  if (std::FILE *f = std::fopen("/proc/self/maps", "r")) {
    char line[512];
    while (std::fgets(line, sizeof line, f))
      if (std::strstr(line, "[heap]")) {
        unsigned long long a = 0, b = 0;
        if (std::sscanf(line, "%llx-%llx", &a, &b) == 2)
          lo = static_cast<std::uintptr_t>(a);
        break;
      }
    std::fclose(f);
  }
  return lo & ~std::uintptr_t{15};
}

Layout &layout() {
  static Layout *l = new Layout{}; // never destroyed: exit procedures may still ask
  if (!l->ready) {
    l->ready = true;
    l->data_lo = reinterpret_cast<std::uintptr_t>(__data_start) & ~std::uintptr_t{15};
    l->data_hi = reinterpret_cast<std::uintptr_t>(_end);
    std::uintptr_t paras = (l->data_hi - l->data_lo + 15) / 16;
    l->sseg = static_cast<std::uint16_t>(l->dseg + (paras > 0x1000 ? paras : 0x1000));
    l->heap_org = static_cast<std::uint16_t>(l->sseg + 0x1000);
    l->heap_lo = heap_start();
    char here;
    l->stack_top = (reinterpret_cast<std::uintptr_t>(&here) + 0x1000) & ~std::uintptr_t{15};
  }
  return *l;
}

std::uint32_t pair(std::uint16_t seg, std::uint32_t ofs) {
  return static_cast<std::uint32_t>(seg) << 16 | (ofs & 0xFFFF);
}

/// A virtual linear address (below A0000h) as a pair with TP's habits: within 64 KB of the
/// segment that starts the area, that segment; further on, a segment per 64 KB.
std::uint32_t split(std::uint16_t base_seg, std::uint32_t delta) {
  return pair(static_cast<std::uint16_t>(base_seg + (delta >> 16) * 0x1000), delta & 0xFFFF);
}

bool in_code(std::uintptr_t a) {
  return a >= reinterpret_cast<std::uintptr_t>(__executable_start) &&
         a < reinterpret_cast<std::uintptr_t>(etext);
}

} // namespace

void init_segments(void *stack_top) {
  Layout &l = layout();
  if (stack_top)
    l.stack_top = (reinterpret_cast<std::uintptr_t>(stack_top) + 15) & ~std::uintptr_t{15};
}

std::uint16_t data_segment() { return layout().dseg; }
std::uint16_t stack_segment() { return layout().sseg; }

std::uint32_t seg_ofs_of(const void *p) {
  if (!p)
    return 0;
  auto a = reinterpret_cast<std::uintptr_t>(p);
  auto m = reinterpret_cast<std::uintptr_t>(memory());
  if (a >= m && a < m + kMemorySize) {
    // The modelled memory: the segments programs spell.
    auto linear = static_cast<std::uint32_t>(a - m);
    if (linear >= 0xB8000 && linear < 0xC0000)
      return pair(kColourSeg, linear - 0xB8000);
    if (linear >= 0xB0000 && linear < 0xB8000)
      return pair(kMonoSeg, linear - 0xB0000);
    if (linear >= 0xF0000 && linear < 0x100000)
      return pair(kRomSeg, linear - 0xF0000);
    if (linear >= 0x400 && linear < 0x500)
      return pair(kBiosDataSeg, linear - 0x400);
    if (linear < 0x400)
      return pair(0, linear);
    if (linear >= kPspSeg * 16u && linear < kPspSeg * 16u + 0x100)
      return pair(kPspSeg, linear - kPspSeg * 16u);
    if (linear >= kEnvSeg * 16u && linear < kEnvSeg * 16u + 0x8000)
      return pair(kEnvSeg, linear - kEnvSeg * 16u);
    if (linear >= 0x100000)
      return pair(0xFFFF, linear - 0xFFFF0);
    return pair(static_cast<std::uint16_t>(linear >> 4), linear & 15);
  }
  Layout &l = layout();
  if (a >= l.data_lo && a < l.data_hi)
    return split(l.dseg, static_cast<std::uint32_t>(a - l.data_lo));
  if (a < l.stack_top && a >= l.stack_top - 0x10000)
    return pair(l.sseg, static_cast<std::uint32_t>(a - (l.stack_top - 0x10000)));
  if (in_code(a)) {
    for (std::size_t i = 0; i < l.code.size(); ++i)
      if (l.code[i] == a)
        return pair(kCodeSeg, static_cast<std::uint32_t>(16 * (i + 1)));
    if (l.code.size() < 4000) {
      l.code.push_back(a);
      return pair(kCodeSeg, static_cast<std::uint32_t>(16 * l.code.size()));
    }
  }
  auto brk = reinterpret_cast<std::uintptr_t>(sbrk(0));
  std::uint32_t heap_space = l.heap_end - l.heap_org * 16u;
  if (a >= l.heap_lo && a < brk && a - l.heap_lo < heap_space) {
    std::uint32_t v = l.heap_org * 16u + static_cast<std::uint32_t>(a - l.heap_lo);
    return pair(static_cast<std::uint16_t>(v >> 4), v & 15);
  }
  for (const Window &w : l.windows)
    if (a >= w.base && a - w.base < 0x10000)
      return pair(w.seg, static_cast<std::uint32_t>(a - w.base));
  // A new window, taken from the top of the heap's range while the heap does not need it.
  std::uint32_t used = brk > l.heap_lo ? static_cast<std::uint32_t>(
                                             std::min<std::uintptr_t>(brk - l.heap_lo, heap_space))
                                       : 0;
  if (l.heap_end - 0x10000 < l.heap_org * 16u + used)
    RunError(203); // the 640 KB are full: no segment is left for this address
  l.heap_end -= 0x10000;
  Window w{(a - 0x8000) & ~std::uintptr_t{15}, static_cast<std::uint16_t>(l.heap_end >> 4)};
  l.windows.push_back(w);
  return pair(w.seg, static_cast<std::uint32_t>(a - w.base));
}

void *native_of(std::uint16_t seg, std::uint16_t ofs, std::uint32_t size) {
  Layout &l = layout();
  std::uint32_t v = seg * 16u + ofs;
  auto fits = [size](std::uintptr_t lo, std::uintptr_t hi, std::uintptr_t a) {
    return a >= lo && a + size <= hi;
  };
  if (seg == kCodeSeg && ofs % 16 == 0 && ofs / 16 >= 1 && ofs / 16 <= l.code.size())
    return reinterpret_cast<void *>(l.code[ofs / 16 - 1]);
  std::uint32_t dv = l.dseg * 16u;
  if (v >= dv && v - dv < l.data_hi - l.data_lo) {
    std::uintptr_t a = l.data_lo + (v - dv);
    return fits(l.data_lo, l.data_hi, a) ? reinterpret_cast<void *>(a) : nullptr;
  }
  std::uint32_t sv = l.sseg * 16u;
  if (v >= sv && v - sv < 0x10000) {
    std::uintptr_t a = l.stack_top - 0x10000 + (v - sv);
    return fits(l.stack_top - 0x10000, l.stack_top, a) ? reinterpret_cast<void *>(a) : nullptr;
  }
  for (const Window &w : l.windows) {
    std::uint32_t wv = w.seg * 16u;
    if (v >= wv && v - wv < 0x10000)
      return v - wv + size <= 0x10000 ? reinterpret_cast<void *>(w.base + (v - wv)) : nullptr;
  }
  std::uint32_t hv = l.heap_org * 16u;
  if (v >= hv && v < l.heap_end) {
    std::uintptr_t a = l.heap_lo + (v - hv);
    auto brk = reinterpret_cast<std::uintptr_t>(sbrk(0));
    return fits(l.heap_lo, brk, a) ? reinterpret_cast<void *>(a) : nullptr;
  }
  return nullptr;
}

std::uint16_t stack_offset(const void *sp) {
  return static_cast<std::uint16_t>(seg_ofs_of(sp) & 0xFFFF);
}

} // namespace pas::pc

namespace pas {
word CSeg() { return pc::kCodeSeg; }
word DSeg() { return pc::data_segment(); }
word SSeg() { return pc::stack_segment(); }
word &PrefixSeg() {
  static word seg = pc::kPspSeg;
  return seg;
}
} // namespace pas
