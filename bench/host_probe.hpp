// How loaded the host is, measured rather than guessed: this VM shares its
// cores with other tenants, and in their busy minutes the store-heavy depth
// walk of a layer of overdraw slows down far more than the arithmetic of
// lighting does. The probe times one of each on this core, so that every
// benchmark run says in which state it was measured.
#pragma once

namespace glim::bench {

struct HostProbe {
    bool available = false;  // false where the CPU has no AVX-512 (the walk's stores are AVX-512)
    double alu_ns = 0;       // a dependent chain of integer multiply-adds, per step
    double store_ns = 0;     // a 16-float masked depth test and two masked stores, in L1, per group
    /// What the store loop costs against the chain: it rises when a
    /// neighbour contends for the core's loads and stores.
    double ratio() const { return alu_ns > 0 ? store_ns / alu_ns : 0; }
};

/// The best of several short runs of each loop (about 50 ms in all).
HostProbe probe_host();

}  // namespace glim::bench
