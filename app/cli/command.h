// The CLI's subcommand registry: each cmd_*.cpp registers itself with a static Registrar, so
// that commands live in their own files and main.cpp never changes.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace famc::cli {

// Configures the subcommand's options on `sub` and returns the function that runs it (exit code).
using CommandSetup = std::function<std::function<int()>(CLI::App* sub)>;

struct CommandInfo {
  std::string name;
  std::string description;
  CommandSetup setup;
};

std::vector<CommandInfo>& Registry();

struct Registrar {
  Registrar(std::string name, std::string description, CommandSetup setup) {
    Registry().push_back({std::move(name), std::move(description), std::move(setup)});
  }
};

}  // namespace famc::cli
