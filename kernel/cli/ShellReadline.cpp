// GNU readline through its callback interface, so that one select() loop serves the keyboard,
// the kernel's output and Ctrl+C, and everything that reaches the terminal is written by the
// thread that owns readline.
#include <readline/history.h>
#include <readline/readline.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>

#include "cli/ShellLineEditor.h"

namespace relact::internal {
namespace {

constexpr int kHistoryLines = 1000;

class ReadlineEditor;
ReadlineEditor* g_editor = nullptr;  // readline's callbacks carry no user data
extern "C" void onReadlineLine(char* line);
extern "C" char** onReadlineComplete(const char* word, int start, int end);

class ReadlineEditor : public LineEditor {
 public:
  ReadlineEditor(const std::string& prompt, std::string historyFile, LineHandler handler,
                 Completer completer)
      : prompt_(prompt),
        historyFile_(std::move(historyFile)),
        handler_(std::move(handler)),
        completer_(std::move(completer)) {
    rl_readline_name = "relact";
    rl_catch_signals = 0;  // Ctrl+C is the kernel's interrupt, handled by the shell
    rl_attempted_completion_function = onReadlineComplete;
    using_history();
    stifle_history(kHistoryLines);
    if (!historyFile_.empty()) read_history(historyFile_.c_str());  // absent the first time
    g_editor = this;
    rl_callback_handler_install(prompt_.c_str(), onReadlineLine);
    installed_ = true;
  }
  ~ReadlineEditor() override {
    close();
    g_editor = nullptr;
  }

  void readAvailable() override { rl_callback_read_char(); }
  bool atEnd() const override { return atEnd_; }

  void print(const std::vector<ShellLine>& lines) override {
    if (lines.empty()) return;
    const bool promptShown = installed_ && !inHandler_;
    if (promptShown) {
      rl_clear_visible_line();
      std::fflush(rl_outstream);  // before lines that go to stderr
    }
    for (const ShellLine& l : lines) {
      std::fprintf(l.stream, "%s\n", l.text.c_str());
      std::fflush(l.stream);
    }
    if (promptShown) rl_forced_update_display();
  }

  void discardLine() override {
    if (!installed_ || inHandler_) return;
    rl_callback_sigcleanup();  // leaves an incremental search or a half-typed key sequence
    rl_free_line_state();
    std::fputs("^C\n", rl_outstream);
    std::fflush(rl_outstream);
    rl_replace_line("", 1);
    history_set_pos(history_length);
    rl_on_new_line();
    rl_redisplay();
  }

  void close() override {
    if (!installed_) return;
    if (!inHandler_ && !atEnd_) {  // the kernel ended the session: no prompt left behind
      rl_clear_visible_line();
      std::fflush(rl_outstream);
    }
    rl_callback_handler_remove();  // restores the terminal; inside the handler: no new prompt
    installed_ = false;
    if (!historyFile_.empty()) history_truncate_file(historyFile_.c_str(), kHistoryLines);
  }

  /// Tab: the completer's words for `word`, never file names.
  char** complete(const char* word, int start) {
    rl_attempted_completion_over = 1;
    const std::vector<std::string> words = completer_(std::string(rl_line_buffer), start, word);
    if (words.empty()) return nullptr;
    // readline's list: [0] is the longest common prefix, then every match, then nullptr.
    std::string common = words.front();
    for (const std::string& c : words)
      common.resize(std::mismatch(common.begin(), common.end(), c.begin(), c.end()).first -
                    common.begin());
    char** list = static_cast<char**>(std::malloc((words.size() + 2) * sizeof(char*)));
    list[0] = strdup(common.c_str());
    for (std::size_t i = 0; i < words.size(); ++i) list[i + 1] = strdup(words[i].c_str());
    list[words.size() + 1] = nullptr;
    if (words.size() == 1) {  // readline wants the single match in [0] alone
      std::free(list[1]);
      list[1] = nullptr;
    }
    return list;
  }

  void onLine(char* line) {
    if (!line) {  // Ctrl+D on an empty line
      std::fputc('\n', rl_outstream);
      atEnd_ = true;
      close();
      return;
    }
    std::string text(line);
    std::free(line);
    remember(text);
    inHandler_ = true;
    handler_(text);
    inHandler_ = false;
  }

 private:
  void remember(const std::string& text) {
    if (text.find_first_not_of(" \t") == std::string::npos) return;
    HIST_ENTRY* last =
        history_length > 0 ? history_get(history_base + history_length - 1) : nullptr;
    if (last && text == last->line) return;
    add_history(text.c_str());
    if (historyFile_.empty()) return;
    int rc = append_history(1, historyFile_.c_str());
    if (rc == ENOENT) rc = write_history(historyFile_.c_str());  // append needs the file
    if (rc != 0 && !historyWarned_) {
      std::fprintf(stderr, "warning: cannot write the history file %s: %s\n", historyFile_.c_str(),
                   std::strerror(rc));
      historyWarned_ = true;
    }
  }

  std::string prompt_;
  std::string historyFile_;
  LineHandler handler_;
  Completer completer_;
  bool installed_ = false;
  bool inHandler_ = false;
  bool atEnd_ = false;
  bool historyWarned_ = false;
};

extern "C" void onReadlineLine(char* line) {
  if (g_editor) g_editor->onLine(line);
}

extern "C" char** onReadlineComplete(const char* word, int start, int) {
  return g_editor ? g_editor->complete(word, start) : nullptr;
}

}  // namespace

std::unique_ptr<LineEditor> makeReadlineEditor(const std::string& prompt,
                                               const std::string& historyFile,
                                               LineEditor::LineHandler handler,
                                               Completer completer) {
  return std::make_unique<ReadlineEditor>(prompt, historyFile, std::move(handler),
                                          std::move(completer));
}

std::string shellHistoryFile() {
  if (const char* file = std::getenv("RELACT_HISTORY")) return file;
  const char* home = std::getenv("HOME");
  return home && *home ? std::string(home) + "/.relact_history" : std::string();
}

}  // namespace relact::internal
