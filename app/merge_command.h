#pragma once
/// @file
/// `awdsim merge OUT SHARD_DIR...`: joins the shard folders of one sweep (sweep/merge.h).

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace awdsim {

class MergeCommand {
 public:
  explicit MergeCommand(CLI::App& app);
  bool parsed() const;
  int Run();

 private:
  CLI::App* command_;
  std::string out_dir_;
  std::vector<std::string> shard_dirs_;
};

}  // namespace awdsim
