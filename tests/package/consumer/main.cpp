// Decides a tiny request/grant spec through the installed library; exit 0 when it is realizable.
#include <gr1x/gr1x.hpp>

#include <iostream>

int main() {
    const char* text =
        "[INPUT]\nreq\n[OUTPUT]\ngrant\n[SYS_TRANS]\ngrant' <-> req'\n[SYS_LIVENESS]\nreq -> grant\n";
    gr1x::parse_result parsed = gr1x::parse_string(text, gr1x::input_format::structuredslugs, "consumer");
    if (!parsed.spec) {
        for (const auto& d : parsed.errors) std::cerr << gr1x::to_string(d) << '\n';
        return 1;
    }
    const gr1x::game g = gr1x::compile(*parsed.spec);
    const gr1x::solve_result r = gr1x::solve(g);
    std::cout << (r.realizable ? "REALIZABLE" : "UNREALIZABLE") << " with " << g.num_states() << " states\n";
    return r.realizable ? 0 : 1;
}
