#pragma once
/// Registration of the `gin` subcommands, one source file each under experiments/commands/.
namespace CLI {
class App;
}

namespace gin::experiments {

void add_train_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_export_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_table_command(CLI::App& app);
void add_plot_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_tsne_command(CLI::App& app);
void add_collect_command(CLI::App& app);
void add_pretrain_command(CLI::App& app);
void add_predict_eval_command(CLI::App& app);

}  // namespace gin::experiments
