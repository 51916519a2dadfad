// Verilator harness for benches/verilator.rs: feeds the generated spanshade_dp the spans of a
// text file (one span a line: nl_x nl_y nl_z np_x np_y np_z len, raw bit patterns in decimal)
// with the same valid/ready handshake as the model's cycle driver, REPS times, and prints
//   cycles pixels seconds checksum
// where checksum folds every output pixel's n_x ^ n_y ^ n_z (raw bits) by wrapping addition,
// as the Rust side does, so the two can be compared. Time is wall time around the loop only.
#include "Vspanshade_dp.h"
#include "verilated.h"
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

struct Span {
    uint64_t w[7];
};

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s SPANS.txt REPS\n", argv[0]);
        return 2;
    }
    std::vector<Span> spans;
    FILE* f = std::fopen(argv[1], "r");
    if (!f) {
        std::perror(argv[1]);
        return 2;
    }
    Span s;
    while (std::fscanf(f, "%lu %lu %lu %lu %lu %lu %lu", &s.w[0], &s.w[1], &s.w[2], &s.w[3],
                       &s.w[4], &s.w[5], &s.w[6]) == 7) {
        spans.push_back(s);
    }
    std::fclose(f);
    const long reps = std::atol(argv[2]);
    VerilatedContext ctx;
    Vspanshade_dp top(&ctx);
    uint64_t cycles = 0, pixels = 0, sum = 0;
    // The first eval() sees clk = 0, so the first rising edge is a real one.
    top.clk = 0;
    top.rst = 1;
    top.in_valid = 0;
    top.eval();
    top.clk = 1;
    top.eval();
    top.clk = 0;
    top.rst = 0;
    top.eval();
    auto t0 = std::chrono::steady_clock::now();
    for (long r = 0; r < reps; r++) {
        size_t k = 0;
        for (;;) {
            top.clk = 0;
            bool have = k < spans.size();
            top.in_valid = have;
            if (have) {
                const Span& p = spans[k];
                top.nl_x = p.w[0];
                top.nl_y = p.w[1];
                top.nl_z = p.w[2];
                top.np_x = p.w[3];
                top.np_y = p.w[4];
                top.np_z = p.w[5];
                top.len = p.w[6];
            }
            top.eval();
            bool accepted = have && top.in_ready;
            if (!have && !top.busy) break;
            top.clk = 1;
            top.eval();
            cycles++;
            if (top.out_valid) {
                pixels++;
                sum += (uint64_t)top.n_x ^ (uint64_t)top.n_y ^ (uint64_t)top.n_z;
            }
            if (accepted) k++;
        }
    }
    auto t1 = std::chrono::steady_clock::now();
    double secs = std::chrono::duration<double>(t1 - t0).count();
    std::printf("%lu %lu %.9f %lu\n", cycles, pixels, secs, sum);
    top.final();
    return 0;
}
