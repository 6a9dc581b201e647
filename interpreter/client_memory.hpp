// The program's memory as GL's vertex arrays see it (gl::ClientMemory): a pointer given
// to gl*Pointer becomes a gl::ArrayRef to its cells, and a draw reads the bytes of
// those cells' object representations, bounds-checked, with errors that name the
// draw, the array, the element and where the pointer was given.
#pragma once

#include "gl/client_arrays.hpp"
#include "interpreter/nodes.hpp"

namespace glim::interp {

class MachineMemory final : public gl::ClientMemory {
  public:
    explicit MachineMemory(Machine& m) : m_(m) {}

    /// The draw call whose reads follow (their errors point at it).
    void set_call(const BuiltinCall* call) { call_ = call; }

    /// The ArrayRef for pointer argument `p` (of element kind `kind`) given at `loc`.
    gl::ArrayRef make_ref(Ptr p, ScalarKind kind, SourceLoc loc) const;

    bool covers(const gl::ArrayRef& ref, std::uint64_t end, const gl::ArrayUse& use) override;
    bool read(const gl::ArrayRef& ref, std::uint64_t offset, std::uint32_t n, std::uint8_t* out,
              const gl::ArrayUse& use) override;

  private:
    [[noreturn]] void fail(const gl::ArrayUse& use, const gl::ArrayRef& ref, const std::string& what) const;

    Machine& m_;
    const BuiltinCall* call_ = nullptr;
};

}  // namespace glim::interp
