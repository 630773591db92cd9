// Write-then-rename: the final name appears only once the content is complete.
#pragma once
#include <string>

namespace hydem {

// Temporary sibling of `path` (same directory, so rename is atomic).
std::string temporary_name(const std::string& path);
// Renames tmp -> path; throws io error naming `path` on failure.
void commit_output(const std::string& tmp, const std::string& path);
// Fails with a clear message when `path` exists and overwriting was not allowed.
void refuse_overwrite(const std::string& path, bool overwrite);
// Fails early when the directory of `path` is missing or not writable.
void check_writable(const std::string& path);

}  // namespace hydem
