// Junction handling of the centerline tree: splits closer than the merge
// factor become one (a trifurcation), split nodes too close to a daughter's
// first node move upstream, and Taubin smoothing removes zig-zag without
// pulling a straight chain off its line.
#include "Errors.h"
#include "TestingMacros.h"
#include "TreeBuilding.h"

namespace {

int AddNode(fc::CenterlineTree& tree, const Eigen::Vector3d& position, int parent, double radius = 1.0, int piece = 0)
{
  fc::CenterlineTreeNode node;
  node.Position = position;
  node.Radius = radius;
  node.Piece = piece;
  node.Parent = parent;
  tree.Nodes.push_back(node);
  const int id = static_cast<int>(tree.Nodes.size()) - 1;
  if (parent >= 0) tree.Nodes[parent].Children.push_back(id);
  return id;
}

int CountSplits(const fc::CenterlineTree& tree)
{
  int n = 0;
  for (const fc::CenterlineTreeNode& node : tree.Nodes) n += node.Children.size() >= 2;
  return n;
}

// Trunk along z with nodes every 0.5 (radius 1), splitting at z = 5 into
// daughter 1 (+x) and a short stem that splits again at z = 5.5.
fc::CenterlineTree TwoCloseSplits()
{
  fc::CenterlineTree tree;
  tree.Root = AddNode(tree, { 0, 0, 0 }, -1, 1.0, -1); // inlet cap
  int last = tree.Root;
  for (int k = 1; k <= 10; ++k) last = AddNode(tree, { 0, 0, 0.5 * k }, last);
  const int split = last; // z = 5
  int a = split;
  for (int k = 1; k <= 8; ++k) a = AddNode(tree, { 0.5 * k, 0, 5 + 0.5 * k }, a, 0.6);
  const int stem = AddNode(tree, { 0, 0, 5.5 }, split, 0.8);
  int b = stem, c = stem;
  for (int k = 1; k <= 8; ++k) b = AddNode(tree, { -0.5 * k, 0.3 * k, 5.5 + 0.5 * k }, b, 0.6);
  for (int k = 1; k <= 8; ++k) c = AddNode(tree, { -0.5 * k, -0.3 * k, 5.5 + 0.5 * k }, c, 0.6);
  return tree;
}

} // namespace

int TestJunctions()
{
  // Merge: two splits 0.5 apart (< 1.5 x radius 1) become one with three daughters.
  {
    fc::CenterlineTree tree = TwoCloseSplits();
    FC_CHECK(CountSplits(tree) == 2);
    fc::TreeParameters parameters;
    parameters.JunctionBackoffFactor = 0;
    fc::BackOffJunctions(tree, parameters);
    FC_CHECK(CountSplits(tree) == 1);
    int daughters = 0;
    for (const fc::CenterlineTreeNode& node : tree.Nodes) daughters = std::max<int>(daughters, node.Children.size());
    FC_CHECK(daughters == 3);
  }
  // No merge when the factor is 0.
  {
    fc::CenterlineTree tree = TwoCloseSplits();
    fc::TreeParameters parameters;
    parameters.JunctionBackoffFactor = 0;
    parameters.JunctionMergeFactor = 0;
    fc::BackOffJunctions(tree, parameters);
    FC_CHECK(CountSplits(tree) == 2);
  }
  // Back-off: the split moves up to the first trunk node at least 1.3 x its
  // radius from every daughter's first node (z <= 4.5 - ...): still one split.
  {
    fc::CenterlineTree tree = TwoCloseSplits();
    fc::TreeParameters parameters;
    fc::BackOffJunctions(tree, parameters);
    FC_CHECK(CountSplits(tree) == 1);
    for (const fc::CenterlineTreeNode& node : tree.Nodes)
    {
      if (node.Children.size() < 2) continue;
      for (int d : node.Children)
      {
        FC_CHECK((tree.Nodes[d].Position - node.Position).norm() >= parameters.JunctionBackoffFactor * node.Radius);
      }
      FC_CHECK(node.Position.z() < 5);
    }
  }
  // Smoothing: a zig-zag chain along z gets straighter; a straight chain stays put.
  {
    fc::CenterlineTree tree;
    tree.Root = AddNode(tree, { 0, 0, 0 }, -1);
    int last = tree.Root;
    for (int k = 1; k <= 20; ++k) last = AddNode(tree, { (k % 2 ? 0.1 : -0.1) * (k < 20), 0, 1.0 * k }, last);
    fc::TreeParameters parameters;
    parameters.SmoothingIterations = 2;
    fc::SmoothTree(tree, parameters);
    double worst = 0;
    for (const fc::CenterlineTreeNode& node : tree.Nodes) worst = std::max(worst, std::abs(node.Position.x()));
    std::printf("zig-zag of 0.1 after smoothing: %.4f\n", worst);
    FC_CHECK(worst < 0.05);
    FC_CHECK_NEAR(tree.Nodes[last].Position.z(), 20, 1e-12);
  }
  // Parameters out of range.
  {
    fc::TreeParameters bad;
    bad.JunctionBackoffFactor = -1;
    FC_CHECK_THROWS(fc::ValidateTreeParameters(bad), fc::InputError);
    bad = fc::TreeParameters();
    bad.JunctionMergeFactor = 11;
    FC_CHECK_THROWS(fc::ValidateTreeParameters(bad), fc::InputError);
    bad = fc::TreeParameters();
    bad.SmoothingIterations = -1;
    FC_CHECK_THROWS(fc::ValidateTreeParameters(bad), fc::InputError);
  }
  return EXIT_SUCCESS;
}

int main()
{
  return fctest::RunReportingExceptions(TestJunctions);
}
