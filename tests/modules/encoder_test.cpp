// Graph-conv block and encoders: shapes, an independent conv2d reference, gradients, clone(),
// permutation equivariance and masking.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "gin/error.h"
#include "gin/options/model.h"
#include "gin/features/social_graph.h"
#include "modules/encoders.h"
#include "modules/graph_conv.h"
#include "modules/heads.h"
#include "tests/modules/module_checks.h"

namespace gm = gin::modules;
using gm::testing::max_abs;

namespace {
constexpr int64_t kB = 3, kC = 10, kH = 8, kN = 6, kHops = 2, kK = kHops + 1;

/// ST-GCN style block in the [B, C, T, N] layout with conv2d and einsum (the reference's way),
/// using the block's parameters: an independent formulation of the same function.
torch::Tensor reference_block(gm::GraphConvBlockImpl& block, const torch::Tensor& x_bctn,
                              const torch::Tensor& a) {
  const auto& o = block.options;
  const int64_t k = o.hops() + 1, cin = o.in_channels(), cout = o.out_channels();
  const int64_t kt = o.temporal_kernel();
  const torch::Tensor w1 = block.graph_weight.permute({0, 2, 1}).reshape({k * cout, cin, 1, 1});
  const torch::Tensor y = torch::conv2d(x_bctn, w1, block.graph_bias.reshape({k * cout}));
  const int64_t b = x_bctn.size(0), t = x_bctn.size(2), n = x_bctn.size(3);
  torch::Tensor g = torch::einsum("bkctv,bkvw->bctw", {y.view({b, k, cout, t, n}), a});
  g = torch::relu(g);
  const torch::Tensor wt = block.temporal_weight.permute({2, 1, 0}).unsqueeze(3);  // [out,in,kt,1]
  torch::Tensor out = torch::conv2d(g, wt, block.temporal_bias, 1, {kt / 2, 0});
  torch::Tensor res = x_bctn;
  if (block.residual_projection) {
    const auto& lin = block.residual_projection;
    res = torch::conv2d(x_bctn, lin->weight.view({cout, cin, 1, 1}), lin->bias);
  }
  return torch::relu(out + res);
}

gm::SocialEncoder small_social(int64_t channels = 16) {
  return gm::SocialEncoder(
      gm::SocialEncoderOptions(kC).channels(channels).gru_hidden(12).hops(kHops));
}

struct Scene {
  torch::Tensor nodes, adjacency, mask, positions;
};

Scene random_scene() {
  torch::manual_seed(7);
  Scene s;
  s.nodes = torch::randn({kB, kC, kH, kN});
  s.adjacency = gm::testing::random_adjacency(kB, kK, kN);
  s.mask = torch::ones({kB, kN});
  s.mask.index_put_({0, 4}, 0.0);
  s.mask.index_put_({2, 1}, 0.0);
  s.positions = torch::randn({kB, kN, 2}) * 8.0;
  return s;
}
}  // namespace

TEST(GraphConvBlock, MatchesConv2dReference) {
  torch::manual_seed(1);
  for (int64_t cout : {10, 16}) {  // identity and projected residual
    gm::GraphConvBlock block(gm::GraphConvBlockOptions(kC, cout).hops(kHops).temporal_kernel(5));
    const torch::Tensor x = torch::randn({kB, kC, kH, kN});
    const torch::Tensor a = gm::testing::random_adjacency(kB, kK, kN);
    const torch::Tensor ours = block->forward_node_major(x.permute({0, 3, 2, 1}).contiguous(), a);
    ASSERT_EQ(ours.sizes(), (std::vector<int64_t>{kB, kN, kH, cout}));
    const torch::Tensor ref = reference_block(*block, x, a);
    EXPECT_LT(max_abs(ours, ref.permute({0, 3, 2, 1})), 1e-4) << "C_out " << cout;
    {  // without autograd the same form runs on detail::matmul (the product kernels where they run)
      torch::NoGradGuard no_grad;
      const torch::Tensor kernels =
          block->forward_node_major(x.permute({0, 3, 2, 1}).contiguous(), a);
      EXPECT_LT(max_abs(kernels, ref.permute({0, 3, 2, 1})), 1e-4) << "C_out " << cout;
    }
    const torch::Tensor conv_form = block->forward(x, a);
    ASSERT_EQ(conv_form.sizes(), (std::vector<int64_t>{kB, cout, kH, kN}));
    EXPECT_LT(max_abs(conv_form, ref), 1e-4) << "C_out " << cout;
  }
}

// The node-major form's autograd node (detail::graph_block) gives the gradients of torch's
// conv form for the input and every parameter: identity and projected residuals, no residual,
// kernels 5 and 1.
TEST(GraphConvBlock, KernelFormGradientsEqualTheConvForm) {
  torch::manual_seed(21);
  struct Case {
    int64_t cout, kernel;
    bool residual;
  };
  for (const Case c :
       {Case{kC, 5, true}, Case{16, 5, true}, Case{16, 1, false}, Case{16, 3, true}}) {
    gm::GraphConvBlock block(gm::GraphConvBlockOptions(kC, c.cout)
                                 .hops(kHops)
                                 .temporal_kernel(c.kernel)
                                 .residual(c.residual));
    const torch::Tensor x = torch::randn({kB, kC, kH, kN}, torch::requires_grad());
    const torch::Tensor a = gm::testing::random_adjacency(kB, kK, kN);
    const torch::Tensor probe = torch::randn({kB, c.cout, kH, kN});
    std::vector<torch::Tensor> wrt = block->parameters();
    wrt.push_back(x);
    const torch::Tensor ours =
        block->forward_node_major(x.permute({0, 3, 2, 1}).contiguous(), a).permute({0, 3, 2, 1});
    const torch::Tensor ref = block->forward(x, a);
    EXPECT_LT(max_abs(ours, ref), 1e-4);
    const auto g = torch::autograd::grad({(ours * probe).sum()}, wrt);
    const auto g_ref = torch::autograd::grad({(ref * probe).sum()}, wrt);
    ASSERT_EQ(g.size(), g_ref.size());
    for (size_t i = 0; i < g.size(); ++i) {
      ASSERT_TRUE(g[i].defined()) << "gradient " << i;
      EXPECT_GT(g_ref[i].abs().max().item<double>(), 0.0) << "gradient " << i;
      EXPECT_LT(max_abs(g[i], g_ref[i]), 1e-4 * std::max(1.0, g_ref[i].abs().max().item<double>()))
          << "C_out " << c.cout << ", kernel " << c.kernel << ", gradient " << i;
    }
  }
}

// An input that needs no gradient (the first block's features) leaves the parameter gradients
// as they were.
TEST(GraphConvBlock, KernelFormParameterGradientsWithoutInputGradient) {
  torch::manual_seed(22);
  gm::GraphConvBlock block(gm::GraphConvBlockOptions(kC, 16).hops(kHops));
  const torch::Tensor x = torch::randn({kB, kN, kH, kC});
  const torch::Tensor a = gm::testing::random_adjacency(kB, kK, kN);
  const torch::Tensor probe = torch::randn({kB, kN, kH, 16});
  const auto g =
      torch::autograd::grad({(block->forward_node_major(x, a) * probe).sum()}, block->parameters());
  const torch::Tensor ref = block->forward(x.permute({0, 3, 2, 1}), a).permute({0, 3, 2, 1});
  const auto g_ref = torch::autograd::grad({(ref * probe).sum()}, block->parameters());
  for (size_t i = 0; i < g.size(); ++i)
    EXPECT_LT(max_abs(g[i], g_ref[i]), 1e-4 * std::max(1.0, g_ref[i].abs().max().item<double>()))
        << "gradient " << i;
}

TEST(GraphConvBlock, KernelOneAndNoResidual) {
  torch::manual_seed(2);
  gm::GraphConvBlock block(gm::GraphConvBlockOptions(kC, 8).temporal_kernel(1).residual(false));
  const torch::Tensor x = torch::randn({kB, kC, kH, kN});
  const torch::Tensor a = gm::testing::random_adjacency(kB, kK, kN);
  EXPECT_FALSE(block->residual_projection);
  // Without a residual the reference is the same formula minus the residual term.
  const auto& o = block->options;
  const torch::Tensor w1 = block->graph_weight.permute({0, 2, 1}).reshape({kK * 8, kC, 1, 1});
  torch::Tensor g = torch::conv2d(x, w1, block->graph_bias.reshape({kK * 8}));
  g = torch::relu(torch::einsum("bkctv,bkvw->bctw", {g.view({kB, kK, 8, kH, kN}), a}));
  const torch::Tensor ref = torch::relu(torch::conv2d(
      g, block->temporal_weight.permute({2, 1, 0}).unsqueeze(3), block->temporal_bias));
  EXPECT_EQ(o.temporal_kernel(), 1);
  EXPECT_LT(max_abs(block->forward_node_major(x.permute({0, 3, 2, 1}).contiguous(), a),
                    ref.permute({0, 3, 2, 1})),
            1e-4);
  {
    torch::NoGradGuard no_grad;
    EXPECT_LT(max_abs(block->forward_node_major(x.permute({0, 3, 2, 1}).contiguous(), a),
                      ref.permute({0, 3, 2, 1})),
              1e-4);
  }
  EXPECT_LT(max_abs(block->forward(x, a), ref), 1e-4);
}

TEST(GraphConvBlock, RejectsEvenKernelAndBadShapes) {
  EXPECT_THROW(gm::GraphConvBlock(gm::GraphConvBlockOptions(4, 4).temporal_kernel(4)), gin::Error);
  gm::GraphConvBlock block(gm::GraphConvBlockOptions(4, 4));
  EXPECT_NO_THROW(
      block->forward_node_major(torch::zeros({1, 3, 5, 4}), torch::zeros({1, 3, 3, 3})));
  EXPECT_THROW(block->forward_node_major(torch::zeros({1, 3, 5, 4}), torch::zeros({1, 3, 4, 4})),
               gin::Error);
  EXPECT_THROW(block->forward_node_major(torch::zeros({1, 3, 5, 4}), torch::zeros({1, 2, 3, 3})),
               gin::Error);
  EXPECT_THROW(block->forward_node_major(torch::zeros({1, 3, 5, 5}), torch::zeros({1, 3, 3, 3})),
               gin::Error);
  EXPECT_NO_THROW(block->forward(torch::zeros({1, 4, 5, 3}), torch::zeros({1, 3, 3, 3})));
  EXPECT_THROW(block->forward(torch::zeros({1, 3, 5, 4}), torch::zeros({1, 3, 4, 4})), gin::Error);
  EXPECT_THROW(block->forward(torch::zeros({1, 4, 5, 3}), torch::zeros({1, 3, 4, 4})), gin::Error);
}

TEST(GraphConvBlock, GradientsAndClone) {
  gm::GraphConvBlock block(gm::GraphConvBlockOptions(kC, 16));
  const torch::Tensor x = torch::randn({kB, kN, kH, kC});
  const torch::Tensor a = gm::testing::random_adjacency(kB, kK, kN);
  gm::testing::expect_gradients_everywhere(
      *block, (block->forward_node_major(x, a) * torch::randn({kB, kN, kH, 16})).sum());
  const torch::Tensor x_bctn = x.permute({0, 3, 2, 1}).contiguous();
  gm::testing::expect_gradients_everywhere(
      *block, (block->forward(x_bctn, a) * torch::randn({kB, 16, kH, kN})).sum());
  auto copy = std::dynamic_pointer_cast<gm::GraphConvBlockImpl>(block->clone());
  gm::testing::expect_clone_equal_and_distinct(*block, *copy);
  torch::NoGradGuard g;
  EXPECT_TRUE(torch::equal(block->forward_node_major(x, a), copy->forward_node_major(x, a)));
}

TEST(SocialEncoder, ShapesGradientsClone) {
  auto enc = small_social();
  const Scene s = random_scene();
  const gm::EncoderOutput out = enc->forward(s.nodes, s.adjacency, s.mask);
  EXPECT_EQ(out.z.sizes(), (std::vector<int64_t>{kB, kN, 12}));
  EXPECT_EQ(out.hidden.sizes(), (std::vector<int64_t>{2, kB * kN, 12}));
  EXPECT_TRUE(torch::allclose(out.hidden[1].view({kB, kN, 12}), out.z));
  EXPECT_EQ(enc->blocks->size(), 3u);
  gm::testing::expect_gradients_everywhere(
      *enc, (out.z * torch::randn_like(out.z)).sum() +
                (out.hidden[0] * torch::randn_like(out.hidden[0])).sum());
  auto copy = std::dynamic_pointer_cast<gm::SocialEncoderImpl>(enc->clone());
  gm::testing::expect_clone_equal_and_distinct(*enc, *copy);
  torch::NoGradGuard g;
  EXPECT_TRUE(torch::equal(copy->forward(s.nodes, s.adjacency, s.mask).z,
                           enc->forward(s.nodes, s.adjacency, s.mask).z));
}

TEST(SocialEncoder, PermutingNonEgoNodesPermutesZAndKeepsHg) {
  torch::NoGradGuard g;
  auto enc = small_social();
  gm::FusionDapHead head(gm::FusionDapHeadOptions().z_dim(12).out_dim(20));
  const Scene s = random_scene();
  const torch::Tensor perm = torch::tensor({0, 3, 5, 1, 2, 4}, torch::kLong);  // ego stays
  const auto base = enc->forward(s.nodes, s.adjacency, s.mask);
  const auto moved =
      enc->forward(s.nodes.index_select(3, perm), gm::testing::permute_adjacency(s.adjacency, perm),
                   s.mask.index_select(1, perm));
  EXPECT_LT(max_abs(moved.z, base.z.index_select(1, perm)), 1e-5);
  const torch::Tensor hg = head->forward(base.z, s.positions, s.mask);
  const torch::Tensor hg_moved =
      head->forward(moved.z, s.positions.index_select(1, perm), s.mask.index_select(1, perm));
  EXPECT_LT(max_abs(hg, hg_moved), 1e-5);
  EXPECT_GT(hg.abs().sum().item<double>(), 0.0);
}

TEST(SocialEncoder, MaskedNodeChangesNothing) {
  torch::NoGradGuard g;
  auto enc = small_social();
  gm::FusionDapHead head(gm::FusionDapHeadOptions().z_dim(12).out_dim(20));
  const Scene s = random_scene();  // node 4 of batch 0 and node 1 of batch 2 are masked
  const auto base = enc->forward(s.nodes, s.adjacency, s.mask);
  Scene t = s;
  t.nodes = s.nodes.clone();
  t.nodes.index_put_({0, torch::indexing::Slice(), torch::indexing::Slice(), 4},
                     torch::randn({kC, kH}) * 100.0);
  t.adjacency = s.adjacency.clone();
  // What the masked node would send to the others (its rows), deliberately non-zero.
  t.adjacency.index_put_({0, torch::indexing::Slice(), 4}, torch::rand({kK, kN}) * 5.0);
  t.positions = s.positions.clone();
  t.positions.index_put_({0, 4}, torch::tensor({0.1, -0.2}));
  const auto changed = enc->forward(t.nodes, t.adjacency, t.mask);
  EXPECT_LT(max_abs(changed.z, base.z), 1e-6);
  EXPECT_LT(max_abs(head->forward(changed.z, t.positions, t.mask),
                    head->forward(base.z, s.positions, s.mask)),
            1e-6);
  // The same change with the node present does change the others: the test can fail.
  const torch::Tensor all = torch::ones({kB, kN});
  EXPECT_GT(max_abs(enc->forward(t.nodes, t.adjacency, all).z.select(1, 0),
                    enc->forward(s.nodes, s.adjacency, all).z.select(1, 0)),
            1e-4);
}

TEST(SocialEncoder, PerFrameMaskZeroesMaskedFrames) {
  torch::NoGradGuard g;
  auto enc = small_social();
  const Scene s = random_scene();
  torch::Tensor frames = torch::ones({kB, kH, kN});
  frames.index_put_({1, torch::indexing::Slice(0, 3), 2}, 0.0);  // node 2 enters late
  Scene t = s;
  t.nodes = s.nodes.clone();
  t.nodes.index_put_({1, torch::indexing::Slice(), torch::indexing::Slice(0, 3), 2}, 42.0);
  EXPECT_LT(max_abs(enc->forward(t.nodes, t.adjacency, frames).z,
                    enc->forward(s.nodes, s.adjacency, frames).z),
            1e-6);
  EXPECT_EQ(gm::node_mask(frames).sizes(), (std::vector<int64_t>{kB, kN}));
  EXPECT_EQ(gm::frame_mask(s.mask, kH).sizes(), (std::vector<int64_t>{kB, kH, kN}));
  EXPECT_THROW(enc->forward(s.nodes, s.adjacency, torch::ones({kB, kH + 1, kN})), gin::Error);
}

TEST(SocialEncoder, RejectsWrongChannels) {
  auto enc = small_social();
  EXPECT_THROW(enc->forward(torch::zeros({1, kC + 1, kH, kN}), torch::zeros({1, kK, kN, kN}),
                            torch::ones({1, kN})),
               gin::Error);
}

TEST(VanillaGruEncoder, ShapesMaskGradients) {
  gm::VanillaGruEncoder enc(gm::VanillaGruEncoderOptions(kC).gru_hidden(12));
  const Scene s = random_scene();
  const auto out = enc->forward(s.nodes, s.adjacency, s.mask);
  EXPECT_EQ(out.z.sizes(), (std::vector<int64_t>{kB, kN, 12}));
  EXPECT_EQ(out.hidden.sizes(), (std::vector<int64_t>{2, kB * kN, 12}));
  gm::testing::expect_gradients_everywhere(*enc, (out.z * torch::randn_like(out.z)).sum());
  torch::NoGradGuard g;
  torch::Tensor changed = s.nodes.clone();
  changed.index_put_({0, torch::indexing::Slice(), torch::indexing::Slice(), 4}, 9.0);  // masked
  changed.index_put_({1, torch::indexing::Slice(), torch::indexing::Slice(), 3}, 9.0);  // valid
  const auto z2 = enc->forward(changed, s.adjacency, s.mask).z;
  EXPECT_LT(max_abs(z2[0], out.z[0]), 1e-6);
  // No graph: the valid node's change stays in its own row.
  EXPECT_GT(max_abs(z2[1][3], out.z[1][3]), 1e-4);
  EXPECT_LT(max_abs(z2[1].index_select(0, torch::tensor({0, 1, 2, 4, 5})),
                    out.z[1].index_select(0, torch::tensor({0, 1, 2, 4, 5}))),
            1e-6);
  auto copy = std::dynamic_pointer_cast<gm::VanillaGruEncoderImpl>(enc->clone());
  gm::testing::expect_clone_equal_and_distinct(*enc, *copy);
}

TEST(RandomNoiseEncoder, SeededNoiseOfTheRightShape) {
  gm::RandomNoiseEncoder enc(gm::RandomNoiseEncoderOptions().gru_hidden(12).seed(5));
  const Scene s = random_scene();
  auto copy = std::dynamic_pointer_cast<gm::RandomNoiseEncoderImpl>(enc->clone());
  const auto a = enc->forward(s.nodes, s.adjacency, s.mask);
  const auto b = enc->forward(s.nodes, s.adjacency, s.mask);
  EXPECT_EQ(a.z.sizes(), (std::vector<int64_t>{kB, kN, 12}));
  EXPECT_EQ(a.hidden.sizes(), (std::vector<int64_t>{2, kB * kN, 12}));
  EXPECT_FALSE(torch::equal(a.z, b.z));                                           // a stream
  EXPECT_TRUE(torch::equal(copy->forward(s.nodes, s.adjacency, s.mask).z, a.z));  // seeded
  EXPECT_NEAR(a.hidden.std().item<double>(), 1.0, 0.2);
}

TEST(ContextEncoder, SwitchesByKindAndRejectsUnknown) {
  gin::ModelOptions model;
  model.channels = 16;
  model.gru_hidden = 12;
  const Scene s = random_scene();
  for (const gin::EncoderKind kind :
       {gin::EncoderKind::social, gin::EncoderKind::vgru, gin::EncoderKind::random_noise}) {
    model.encoder = kind;
    gm::ContextEncoder enc(gm::context_encoder_options(model, kC, kHops, 3));
    EXPECT_EQ(enc->output_dim(), 12);
    const auto out = enc->forward(s.nodes, s.adjacency, s.mask);
    EXPECT_EQ(out.z.sizes(), (std::vector<int64_t>{kB, kN, 12})) << gin::config::name_of(kind);
    EXPECT_EQ(static_cast<bool>(enc->social), kind == gin::EncoderKind::social);
    EXPECT_EQ(static_cast<bool>(enc->vgru), kind == gin::EncoderKind::vgru);
    auto copy = std::dynamic_pointer_cast<gm::ContextEncoderImpl>(enc->clone());
    if (kind != gin::EncoderKind::random_noise) {
      gm::testing::expect_clone_equal_and_distinct(*enc, *copy);
      torch::NoGradGuard g;
      EXPECT_TRUE(torch::equal(copy->forward(s.nodes, s.adjacency, s.mask).z,
                               enc->forward(s.nodes, s.adjacency, s.mask).z));
    }
  }
  model.encoder = gin::EncoderKind::hmm;
  EXPECT_THROW(gm::ContextEncoder(gm::context_encoder_options(model, kC, kHops)), gin::Error);
}

TEST(ContextEncoder, OwnMotionFeedsTheInnerEncoderTheAppendedChannels) {
  gin::ModelOptions model;
  model.channels = 16;
  model.gru_hidden = 12;
  model.own_motion = true;
  const Scene s = random_scene();
  for (const gin::EncoderKind kind : {gin::EncoderKind::social, gin::EncoderKind::vgru}) {
    model.encoder = kind;
    gm::ContextEncoder enc(gm::context_encoder_options(model, kC, kHops, 3));
    torch::NoGradGuard g;
    const torch::Tensor input = gin::features::with_own_motion(s.nodes);
    const torch::Tensor z = enc->forward(s.nodes, s.adjacency, s.mask).z;
    const torch::Tensor inner = kind == gin::EncoderKind::social
                                    ? enc->social->forward(input, s.adjacency, s.mask).z
                                    : enc->vgru->forward(input, s.adjacency, s.mask).z;
    EXPECT_TRUE(torch::equal(z, inner)) << gin::config::name_of(kind);
    EXPECT_THROW(enc->forward(input, s.adjacency, s.mask), gin::Error);  // 15 channels given
  }
  // V-GRU runs one GRU per node: without own_motion the ego's channels never reach another
  // node; with it, every node's own velocity holds the ego's.
  torch::NoGradGuard g;
  using torch::indexing::Slice;
  torch::Tensor faster = s.nodes.clone();
  faster.index_put_({Slice(), gin::features::kChannelVx, Slice(), 0},
                    faster.index({Slice(), gin::features::kChannelVx, Slice(), 0}) + 3.0);
  model.encoder = gin::EncoderKind::vgru;
  for (const bool own : {false, true}) {
    model.own_motion = own;
    gm::ContextEncoder enc(gm::context_encoder_options(model, kC, kHops, 3));
    const torch::Tensor before = enc->forward(s.nodes, s.adjacency, s.mask).z;
    const torch::Tensor after = enc->forward(faster, s.adjacency, s.mask).z;
    const double others = max_abs(before.index({1, Slice(1)}), after.index({1, Slice(1)}));
    if (own)
      EXPECT_GT(others, 1e-4);
    else
      EXPECT_EQ(others, 0.0);
  }
}

TEST(SocialEncoder, FusedInferenceGruMatchesNativeGru) {
  // Without gradients the encoders run a fused GRU; with gradients torch::nn::GRU.
  const Scene s = random_scene();
  auto social = small_social();
  gm::VanillaGruEncoder vgru(gm::VanillaGruEncoderOptions(kC).gru_hidden(12).gru_layers(3));
  const auto native_social = social->forward(s.nodes, s.adjacency, s.mask);
  const auto native_vgru = vgru->forward(s.nodes, s.adjacency, s.mask);
  ASSERT_TRUE(native_social.z.requires_grad());
  torch::NoGradGuard g;
  const auto fused_social = social->forward(s.nodes, s.adjacency, s.mask);
  const auto fused_vgru = vgru->forward(s.nodes, s.adjacency, s.mask);
  EXPECT_LT(max_abs(fused_social.hidden, native_social.hidden), 1e-5);
  EXPECT_LT(max_abs(fused_vgru.hidden, native_vgru.hidden), 1e-5);
  EXPECT_EQ(fused_vgru.hidden.sizes(), (std::vector<int64_t>{3, kB * kN, 12}));
  EXPECT_GT(native_social.z.abs().max().item<double>(), 1e-3);
}

TEST(SocialEncoder, LargeBatchEqualsSmallBatchChunks) {
  // 60 samples at once (split over row blocks and threads by the kernels) equal chunks of 3.
  torch::NoGradGuard g;
  auto enc = small_social();
  torch::manual_seed(12);
  const int64_t big = 60;
  const torch::Tensor nodes = torch::randn({big, kC, kH, kN});
  const torch::Tensor adjacency = gm::testing::random_adjacency(big, kK, kN);
  const torch::Tensor mask = (torch::rand({big, kN}) < 0.7).to(torch::kFloat);
  const auto whole = enc->forward(nodes, adjacency, mask);
  std::vector<torch::Tensor> parts;
  for (int64_t i = 0; i < big; i += kB)
    parts.push_back(
        enc->forward(nodes.narrow(0, i, kB), adjacency.narrow(0, i, kB), mask.narrow(0, i, kB)).z);
  EXPECT_LT(max_abs(whole.z, torch::cat(parts, 0)), 1e-5);
}
