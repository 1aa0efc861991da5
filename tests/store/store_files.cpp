#include "tests/store/store_files.hpp"

#include <fcntl.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "tests/store/command.hpp"

namespace evocpg::testing {

std::map<std::string, std::string> directory_contents(const std::filesystem::path& directory) {
  std::map<std::string, std::string> contents;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    // The writer's lock names whoever last took it (a resume that then refuses the store
    // takes it too); it is no part of the store.
    if (entry.path().filename() == "writer.lock") continue;
    contents[entry.path().filename().string()] = read_text(entry.path());
  }
  return contents;
}

void run_sql(const std::filesystem::path& database, const std::string& statements) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(database.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
    const std::string message = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    throw std::runtime_error(database.string() + ": " + message);
  }
  char* error = nullptr;
  const int code = sqlite3_exec(db, statements.c_str(), nullptr, nullptr, &error);
  const std::string message = error ? error : "";
  sqlite3_free(error);
  sqlite3_close(db);
  if (code != SQLITE_OK) throw std::runtime_error(statements + ": " + message);
}

int run_as_nobody(const std::vector<std::string>& arguments, const std::filesystem::path& log) {
  std::vector<std::string> argv_text{"/usr/bin/setpriv", "--reuid=65534",
                                     "--regid=65534",    "--clear-groups",
                                     "--inh-caps=-all",  evocpg_executable().string()};
  argv_text.insert(argv_text.end(), arguments.begin(), arguments.end());
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    dup2(out, STDOUT_FILENO);
    dup2(out, STDERR_FILENO);
    std::vector<char*> argv;
    for (auto& a : argv_text) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream cells(line);
    for (std::string field; std::getline(cells, field, ',');) fields.push_back(field);
    rows.push_back(std::move(fields));
  }
  return rows;
}

}  // namespace evocpg::testing
