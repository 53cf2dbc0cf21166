#include "usv/nn/model_file.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "file_support.hpp"
#include "test_support.hpp"

namespace usv::nn {
namespace {

Architecture actor_architecture() {
  Architecture a;
  a.image = ImageShape{1, 5, 5};
  a.conv_channels = {4, 4};
  a.scalar_dim = 3;
  a.hidden = {8, 8};
  a.activation = Activation::relu;
  a.output_dim = 8;
  return a;
}

Architecture critic_architecture() {
  Architecture a = actor_architecture();
  a.output_dim = 1;
  a.activation = Activation::tanh;
  return a;
}

void expect_same_parameters(const Network& a, const Network& b) {
  ASSERT_EQ(a.parameters().size(), b.parameters().size());
  for (std::size_t i = 0; i < a.parameters().size(); ++i) {
    const auto& x = *a.parameters()[i].value;
    const auto& y = *b.parameters()[i].value;
    ASSERT_EQ(x.size(), y.size());
    EXPECT_EQ(std::memcmp(x.data(), y.data(), sizeof(float) * x.size()), 0)
        << a.parameters()[i].name;
  }
}

void expect_network_error(const std::string& path, const std::string& name,
                          const std::string& fragment) {
  try {
    load_network(path, name);
    ADD_FAILURE() << "loaded network '" << name << "' from " << path;
  } catch (const ModelFileError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find(fragment), std::string::npos)
        << "expected \"" << fragment << "\" in: " << message;
  }
}

TEST(ModelFile, ActorAndCriticRoundTripInOneFileAndGiveTheSameOutputs) {
  test::TempDir dir;
  const std::string path = dir.file("ppo.safetensors");
  Rng rng(3);
  Network actor(actor_architecture(), rng, {std::sqrt(2.0), 0.01});
  Network critic(critic_architecture(), rng);
  save_networks(path, {{"actor", &actor}, {"critic", &critic}},
                {{"algorithm", R"({"name": "ppo"})"}, {"seed", "3"}});

  const SafetensorsFile file = load_safetensors(path);
  EXPECT_EQ(network_names(file), (std::vector<std::string>{"actor", "critic"}));
  EXPECT_EQ(file.metadata.at("seed"), "3");
  EXPECT_TRUE(file.tensors.count("actor.conv.0.weight"));
  EXPECT_TRUE(file.tensors.count("critic.head.bias"));
  Network loaded_actor = load_network(file, "actor");
  Network loaded_critic = load_network(file, "critic");
  EXPECT_EQ(loaded_actor.architecture(), actor.architecture());
  expect_same_parameters(actor, loaded_actor);
  expect_same_parameters(critic, loaded_critic);

  const Matrix observation =
      test::random_matrix(actor_architecture().observation_dim(), 4, 9).cast<float>();
  const Matrix expected = actor.forward(observation);
  EXPECT_EQ(loaded_actor.forward(observation), expected);
}

TEST(ModelFile, LoadsParametersIntoAnExistingNetworkOfTheSameArchitecture) {
  test::TempDir dir;
  const std::string path = dir.file("net.safetensors");
  Rng rng(4);
  Network saved(critic_architecture(), rng);
  save_network(path, "critic", saved);
  Network resumed(critic_architecture());
  load_parameters(load_safetensors(path), "critic", resumed);
  expect_same_parameters(saved, resumed);

  Network other(actor_architecture());
  EXPECT_THROW(load_parameters(load_safetensors(path), "critic", other), ModelFileError);
}

TEST(ModelFile, RefusesCallerMetadataThatCollidesWithNetworkKeys) {
  test::TempDir dir;
  Network net(critic_architecture());
  EXPECT_THROW(save_network(dir.file("x"), "critic", net, {{"critic.architecture", "{}"}}),
               ModelFileError);
  EXPECT_THROW(save_network(dir.file("x"), "critic", net, {{"networks", "[]"}}), ModelFileError);
  EXPECT_THROW(save_network(dir.file("x"), "bad.name", net), ModelFileError);
}

// Saves a valid critic file, then lets the test rewrite its tensors or metadata.
std::string write_modified(const test::TempDir& dir, const std::string& file_name,
                           void (*modify)(TensorMap&, Metadata&)) {
  const std::string good = dir.file("good.safetensors");
  Rng rng(5);
  Network net(critic_architecture(), rng);
  save_network(good, "critic", net);
  SafetensorsFile file = load_safetensors(good);
  file.metadata.erase("format");
  file.metadata.erase("format_version");
  modify(file.tensors, file.metadata);
  const std::string path = dir.file(file_name);
  save_safetensors(path, file.tensors, file.metadata);
  return path;
}

TEST(ModelFile, ReportsAMissingArchitecture) {
  test::TempDir dir;
  const std::string path = write_modified(
      dir, "no_arch.safetensors", [](TensorMap&, Metadata& m) { m.erase("critic.architecture"); });
  expect_network_error(path, "critic", "metadata key 'critic.architecture' is missing");
  expect_network_error(path, "actor", "no network named 'actor'");
}

TEST(ModelFile, ReportsAnInvalidArchitecture) {
  test::TempDir dir;
  const std::string path = write_modified(dir, "bad_arch.safetensors", [](TensorMap&, Metadata& m) {
    m["critic.architecture"] = R"({"scalar_dim": 3, "output_dim": 1, "activation": "gelu"})";
  });
  expect_network_error(path, "critic", "\"activation\"");
}

// A model file of a few kB whose architecture claims two hidden layers of 10^6: the network
// (10^12 parameters, 4 TB) was allocated before any tensor was checked, and std::bad_alloc
// escaped. Now the architecture's parameter count is checked against the file's values first.
TEST(ModelFile, RefusesAnArchitectureFarLargerThanTheFileBeforeAllocating) {
  test::TempDir dir;
  const std::string path = write_modified(dir, "huge.safetensors", [](TensorMap&, Metadata& m) {
    m["critic.architecture"] =
        R"({"scalar_dim": 3, "hidden": [1000000, 1000000], "output_dim": 1})";
  });
  expect_network_error(path, "critic", "network 'critic': its architecture has 1000006000001");
}

TEST(ModelFile, RefusesAnArchitectureSizeBeyondTheLimit) {
  test::TempDir dir;
  const std::string path = write_modified(dir, "wide.safetensors", [](TensorMap&, Metadata& m) {
    m["critic.architecture"] = R"({"image": [1, 4000000000, 4000000000], "output_dim": 1})";
  });
  expect_network_error(path, "critic", "\"image\" dimensions must be at most 1048576");
}

TEST(ModelFile, ReportsAMissingTensor) {
  test::TempDir dir;
  const std::string path = write_modified(
      dir, "missing.safetensors", [](TensorMap& t, Metadata&) { t.erase("critic.mlp.1.bias"); });
  expect_network_error(path, "critic", "tensor 'critic.mlp.1.bias' is missing");
}

TEST(ModelFile, ReportsATensorOfTheWrongShape) {
  test::TempDir dir;
  const std::string path = write_modified(dir, "shape.safetensors", [](TensorMap& t, Metadata&) {
    t["critic.head.weight"].shape = {8, 1};
  });
  expect_network_error(
      path, "critic",
      "tensor 'critic.head.weight' has shape [8, 1], the architecture needs [1, 8]");
}

TEST(ModelFile, ReportsATensorTheArchitectureDoesNotHave) {
  test::TempDir dir;
  const std::string path = write_modified(dir, "extra.safetensors", [](TensorMap& t, Metadata&) {
    t["critic.mlp.2.weight"] = {{1}, {0.0f}};
  });
  expect_network_error(path, "critic", "'critic.mlp.2.weight' is not a parameter");
}

}  // namespace
}  // namespace usv::nn
