// The accelerated implementations against the modules' torch forms over a grid of options:
// channels (1, odd, on and off the vector widths), hops 0 to 4, temporal kernels 1 to 7 (longer
// than the sequence too), with and without residual, GRU layers 1 to 3 and hidden sizes 1 to
// 64, batches of one row up to several row blocks over the threads; values and every gradient.
// ctest runs the module suite once per kernel form the processor has and with the kernels off
// (GIN_KERNELS), so each form is checked here against the same torch reference.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <sstream>
#include <string>
#include <vector>

#include "modules/decoder.h"
#include "modules/detail/gru_inference.h"
#include "modules/detail/gru_rollout.h"
#include "modules/detail/sgemm.h"
#include "modules/graph_conv.h"
#include "tests/modules/module_checks.h"

namespace gm = gin::modules;
namespace gd = gin::modules::detail;
using gm::testing::max_abs;

namespace {

/// Tolerance relative to the reference's size (at least absolute 1e-4 around 1).
double tolerance(const torch::Tensor& ref, double rel = 1e-4) {
  return rel * std::max(1.0, ref.abs().max().item<double>());
}

/// ours and ref equal in value and in the gradient of sum(probe * .) for every tensor of wrt.
void expect_same_function(const torch::Tensor& ours, const torch::Tensor& ref,
                          const std::vector<torch::Tensor>& wrt, const std::string& what) {
  ASSERT_EQ(ours.sizes(), ref.sizes()) << what;
  EXPECT_LT(max_abs(ours, ref), tolerance(ref)) << what;
  const torch::Tensor probe = torch::randn(ref.sizes());
  const auto g = torch::autograd::grad({(ours * probe).sum()}, wrt, {}, true, false, true);
  const auto g_ref = torch::autograd::grad({(ref * probe).sum()}, wrt, {}, true, false, true);
  ASSERT_EQ(g.size(), g_ref.size());
  for (size_t i = 0; i < g.size(); ++i) {
    // A tensor one form does not use has no gradient there; the other's must then be zero
    // (the decoder's teacher at horizon 1, whose only step reads no teacher frame).
    const torch::Tensor gi = g[i].defined() ? g[i] : torch::zeros_like(wrt[i]);
    const torch::Tensor ri = g_ref[i].defined() ? g_ref[i] : torch::zeros_like(wrt[i]);
    EXPECT_LT(max_abs(gi, ri), tolerance(ri)) << what << ", gradient " << i;
  }
}

struct BlockCase {
  int64_t cin, cout, hops, kernel;
  bool residual;
  int64_t batch, nodes, frames;
  std::string label() const {
    std::ostringstream s;
    s << "C " << cin << "->" << cout << ", hops " << hops << ", kernel " << kernel
      << (residual ? ", residual" : ", no residual") << ", B " << batch << ", N " << nodes << ", T "
      << frames;
    return s.str();
  }
};

}  // namespace

// The form the encoder runs (forward_node_major: the kernel where it serves the input, else
// torch's products) equals the reference form (conv2d + einsum), with gradients on and off.
TEST(KernelGrid, GraphBlockEqualsTheReferenceOverOptions) {
  torch::manual_seed(31);
  const std::vector<BlockCase> cases = {
      {1, 1, 0, 1, true, 1, 1, 1},      {3, 3, 1, 3, true, 2, 5, 4},
      {3, 8, 2, 5, true, 3, 6, 7},      {17, 16, 3, 5, true, 2, 7, 9},
      {16, 17, 2, 3, false, 1, 10, 24}, {10, 64, 2, 5, true, 5, 10, 8},
      {64, 64, 2, 5, true, 2, 10, 24},  {5, 7, 0, 1, false, 4, 3, 2},
      {2, 33, 1, 7, true, 1, 4, 3},     {8, 8, 4, 5, false, 9, 2, 5},
      {7, 9, 2, 3, true, 50, 6, 4},
  };
  for (const BlockCase& c : cases) {
    gm::GraphConvBlock block(gm::GraphConvBlockOptions(c.cin, c.cout)
                                 .hops(c.hops)
                                 .temporal_kernel(c.kernel)
                                 .residual(c.residual));
    const torch::Tensor x =
        torch::randn({c.batch, c.cin, c.frames, c.nodes}, torch::requires_grad());
    const torch::Tensor a = gm::testing::random_adjacency(c.batch, c.hops + 1, c.nodes);
    const torch::Tensor ref = block->forward(x, a);
    const torch::Tensor ours =
        block->forward_node_major(x.permute({0, 3, 2, 1}).contiguous(), a).permute({0, 3, 2, 1});
    std::vector<torch::Tensor> wrt = block->parameters();
    wrt.push_back(x);
    expect_same_function(ours, ref, wrt, c.label());
    torch::NoGradGuard no_grad;
    const torch::Tensor plain =
        block->forward_node_major(x.permute({0, 3, 2, 1}).contiguous(), a).permute({0, 3, 2, 1});
    EXPECT_LT(max_abs(plain, ref), tolerance(ref)) << c.label() << ", no gradients";
  }
}

// The GRU kernels (training: one autograd node; inference: the blocked no-grad form) equal
// torch::nn::GRU in final states and in the gradients of every parameter, the input and h0.
// Where the kernels are off neither may be chosen.
TEST(KernelGrid, GruKernelsEqualTorchGruOverOptions) {
  torch::manual_seed(32);
  struct Case {
    int64_t layers, in, hidden, rows, steps;
  };
  for (const Case c : {Case{1, 1, 1, 1, 1}, Case{1, 2, 5, 3, 2}, Case{2, 7, 16, 47, 9},
                       Case{3, 5, 33, 49, 4}, Case{2, 64, 64, 97, 24}, Case{1, 10, 12, 1, 24}}) {
    const std::string what = "layers " + std::to_string(c.layers) + ", in " + std::to_string(c.in) +
                             ", hidden " + std::to_string(c.hidden) + ", rows " +
                             std::to_string(c.rows) + ", steps " + std::to_string(c.steps);
    torch::nn::GRU gru(
        torch::nn::GRUOptions(c.in, c.hidden).num_layers(c.layers).batch_first(true));
    const torch::Tensor x = torch::randn({c.rows, c.steps, c.in}, torch::requires_grad());
    const torch::Tensor h0 = torch::randn({c.layers, c.rows, c.hidden}, torch::requires_grad());
    EXPECT_EQ(gd::gru_kernel_supports(*gru, x), gd::sgemm_available()) << what;
    if (gd::gru_kernel_supports(*gru, x)) {
      std::vector<torch::Tensor> wrt = gru->parameters();
      wrt.push_back(x);
      wrt.push_back(h0);
      expect_same_function(gd::gru_rollout_final_states(*gru, x, h0),
                           std::get<1>(gru->forward(x, h0)), wrt, what + ", training");
    }
    torch::NoGradGuard no_grad;
    if (gd::gru_kernel_supports(*gru, x)) {
      const torch::Tensor ref = std::get<1>(gru->forward(x));
      EXPECT_LT(max_abs(gd::gru_final_hidden(*gru, x), ref), tolerance(ref))
          << what << ", inference";
    }
  }
}

// The decoder (the rollout node when training, the fused step without gradients where the
// kernels run) equals the decoder written out step by step on torch::nn::GRU's forward, over
// layers, hidden sizes, batches and horizons (teacher forcing 1, no dropout: deterministic).
TEST(KernelGrid, DecoderEqualsTheStepwiseTorchDecoderOverOptions) {
  torch::manual_seed(33);
  struct Case {
    int64_t layers, hidden, batch, nodes, horizon;
  };
  for (const Case c :
       {Case{1, 1, 1, 1, 1}, Case{1, 7, 3, 5, 5}, Case{2, 16, 13, 4, 12}, Case{3, 9, 2, 10, 3}}) {
    const std::string what = "layers " + std::to_string(c.layers) + ", hidden " +
                             std::to_string(c.hidden) + ", B " + std::to_string(c.batch) + ", N " +
                             std::to_string(c.nodes) + ", horizon " + std::to_string(c.horizon);
    gm::TrajectoryDecoder dec(
        gm::TrajectoryDecoderOptions().gru_hidden(c.hidden).gru_layers(c.layers).dropout(0.0));
    const int64_t rows = c.batch * c.nodes;
    const torch::Tensor hidden = torch::randn({c.layers, rows, c.hidden}, torch::requires_grad());
    const torch::Tensor last = (torch::randn({c.batch, c.nodes, 2}) * 0.5).requires_grad_(true);
    const torch::Tensor current = torch::randn({c.batch, c.nodes, 2}) * 10.0;
    const torch::Tensor teacher =
        (torch::randn({c.batch, c.nodes, c.horizon, 2}) * 0.5).requires_grad_(true);
    auto reference = [&](bool forcing) {
      torch::Tensor input = last.reshape({rows, 1, 2}), state = hidden;
      std::vector<torch::Tensor> steps;
      for (int64_t t = 0; t < c.horizon; ++t) {
        torch::Tensor out;
        std::tie(out, state) = dec->gru->forward(input, state);
        const torch::Tensor displacement = dec->output->forward(torch::tanh(out)) + input;
        steps.push_back(displacement);
        input = forcing ? teacher.reshape({rows, c.horizon, 2}).narrow(1, t, 1) : displacement;
      }
      return torch::cat(steps, 1).view({c.batch, c.nodes, c.horizon, 2}).cumsum(2) +
             current.unsqueeze(2);
    };
    std::vector<torch::Tensor> wrt = dec->parameters();
    wrt.push_back(hidden);
    wrt.push_back(last);
    wrt.push_back(teacher);
    expect_same_function(dec->forward(hidden, last, current, c.horizon, teacher, 1.0).positions,
                         reference(true), wrt, what + ", teacher forcing");
    wrt.pop_back();
    expect_same_function(dec->forward(hidden, last, current, c.horizon).positions, reference(false),
                         wrt, what + ", free running");
    torch::NoGradGuard no_grad;
    const torch::Tensor ref = reference(false);
    EXPECT_LT(max_abs(dec->forward(hidden, last, current, c.horizon).positions, ref),
              tolerance(ref))
        << what << ", no gradients";
  }
}
