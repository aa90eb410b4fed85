#include "CenterlineTree.h"

#include <algorithm>

namespace fc {

void CenterlineTree::Compact(const std::vector<char>& keep)
{
  std::vector<int> newId(this->Nodes.size(), -1);
  int n = 0;
  for (size_t i = 0; i < this->Nodes.size(); ++i)
  {
    if (keep[i])
    {
      newId[i] = n++;
    }
  }
  std::vector<CenterlineTreeNode> nodes;
  nodes.reserve(n);
  for (size_t i = 0; i < this->Nodes.size(); ++i)
  {
    if (!keep[i])
    {
      continue;
    }
    CenterlineTreeNode node = this->Nodes[i];
    node.Parent = node.Parent >= 0 ? newId[node.Parent] : -1;
    std::vector<int> children;
    for (int c : node.Children)
    {
      if (newId[c] >= 0)
      {
        children.push_back(newId[c]);
      }
    }
    node.Children = children;
    nodes.push_back(std::move(node));
  }
  this->Nodes = std::move(nodes);
  this->Root = this->Root >= 0 ? newId[this->Root] : -1;
}

void CenterlineTree::Bypass(int n)
{
  CenterlineTreeNode& node = this->Nodes[n];
  const int parent = node.Parent;
  const int child = node.Children.front();
  std::replace(this->Nodes[parent].Children.begin(), this->Nodes[parent].Children.end(), n, child);
  this->Nodes[child].Parent = parent;
  node.Parent = -1;
  node.Children.clear();
}

std::vector<TreeBranch> SplitIntoBranches(const CenterlineTree& tree)
{
  std::vector<TreeBranch> branches;
  if (tree.Root < 0)
  {
    return branches;
  }
  // (start node, first node after it or -1 for the root branch, parent branch)
  struct Pending { int Start; int Next; int Parent; };
  std::vector<Pending> stack{ { tree.Root, -1, -1 } };
  while (!stack.empty())
  {
    const Pending pending = stack.back();
    stack.pop_back();
    TreeBranch branch;
    branch.Parent = pending.Parent;
    branch.Nodes.push_back(pending.Start);
    int current = pending.Next >= 0 ? pending.Next : pending.Start;
    if (pending.Next >= 0)
    {
      branch.Nodes.push_back(current);
    }
    while (tree.Nodes[current].Children.size() == 1)
    {
      current = tree.Nodes[current].Children.front();
      branch.Nodes.push_back(current);
    }
    const int id = static_cast<int>(branches.size());
    if (branch.Parent >= 0)
    {
      branches[branch.Parent].Children.push_back(id);
    }
    if (tree.Nodes[current].Children.empty())
    {
      branch.EndBoundaryId = tree.Nodes[current].BoundaryId;
    }
    branches.push_back(branch);
    const std::vector<int>& children = tree.Nodes[current].Children;
    if (children.size() >= 2)
    {
      for (auto c = children.rbegin(); c != children.rend(); ++c)
      {
        stack.push_back({ current, *c, id });
      }
    }
  }
  return branches;
}

} // namespace fc
