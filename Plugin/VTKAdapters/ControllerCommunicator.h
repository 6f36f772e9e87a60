// SPDX-License-Identifier: BSD-3-Clause
// gve::Communicator over VTK's process controller (the plugin's VTK adapters).
#pragma once

#include "Communicator.h"

class vtkInformation;
class vtkMultiProcessController;

namespace gve
{
namespace vtkhelpers
{

/// The ranks of this ParaView process group: the one place the plugin
/// reaches vtkMultiProcessController::GetGlobalController() (serial when
/// there is none, as in the GUI's built-in server). The core's collectives
/// go through the gve::Communicator interface; controller() is for the few
/// exchanges that move VTK arrays (the piece borders, the label-map gather).
class ControllerCommunicator final : public Communicator
{
public:
  int rank() const override;
  int size() const override;
  void allReduce(const std::int64_t* in, std::int64_t* out, std::size_t n, ReduceOp op) override;
  void allReduce(const std::uint64_t* in, std::uint64_t* out, std::size_t n, ReduceOp op) override;
  void allReduce(const double* in, double* out, std::size_t n, ReduceOp op) override;
  void broadcast(void* data, std::size_t bytes, int root) override;
  std::vector<std::uint32_t> allGather(const std::vector<std::uint32_t>& mine) override;
  using Communicator::allReduce;
  using Communicator::broadcast;

  /// The controller itself, or nullptr without one.
  vtkMultiProcessController* controller() const;

private:
  template<typename T, typename VtkT>
  void reduceThrough(const T* in, T* out, std::size_t n, ReduceOp op);
};

/// A writer's update request for its input: this rank's piece of as many
/// as there are ranks, as the views ask. vtkWriter asks every rank for the
/// whole data, and the filter would re-analyse the whole volume on every
/// rank just to write.
void requestThisRanksPiece(vtkInformation* inputInformation);

} // namespace vtkhelpers
} // namespace gve
