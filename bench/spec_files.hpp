#pragma once
// The spec files a benchmark runner is given: files as named, directories searched
// recursively for spec files (by default *.slugsin and *.structuredslugs), each directory's
// finds sorted by path.

#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace gr1x::bench {

namespace fs = std::filesystem;

/// Bad usage of a runner: printed, exit status 2.
struct usage_failure {
    std::string message;
};

struct spec_file {
    fs::path path;
    std::string shown;  ///< relative to the directory given on the command line
};

/// slugs' formats; runners that also read LTLMoP specs add ".spec".
inline const std::vector<std::string> slugs_extensions = {".slugsin", ".structuredslugs"};

inline bool is_spec_name(const fs::path& p, const std::vector<std::string>& extensions) {
    return std::find(extensions.begin(), extensions.end(), p.extension().string()) != extensions.end();
}

inline std::vector<spec_file> collect_specs(const std::vector<std::string>& inputs,
                                            const std::vector<std::string>& extensions = slugs_extensions) {
    std::vector<spec_file> specs;
    for (const std::string& input : inputs) {
        const fs::path root(input);
        std::error_code ec;
        if (fs::is_directory(root, ec)) {
            std::vector<spec_file> found;
            for (auto it = fs::recursive_directory_iterator(root, fs::directory_options::follow_directory_symlink, ec);
                 !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
                if (it->is_regular_file(ec) && is_spec_name(it->path(), extensions))
                    found.push_back({it->path(), it->path().lexically_relative(root).generic_string()});
            }
            if (ec) throw usage_failure{fmt::format("cannot read directory '{}': {}", input, ec.message())};
            std::sort(found.begin(), found.end(),
                      [](const spec_file& a, const spec_file& b) { return a.shown < b.shown; });
            specs.insert(specs.end(), found.begin(), found.end());
        } else if (fs::is_regular_file(root, ec)) {
            specs.push_back({root, root.generic_string()});
        } else {
            throw usage_failure{fmt::format("no such file or directory: '{}'", input)};
        }
    }
    return specs;
}

}  // namespace gr1x::bench
