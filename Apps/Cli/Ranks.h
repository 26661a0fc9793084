// SPDX-License-Identifier: BSD-3-Clause
// The processes of one run. Under mpirun, in a build with VTK's ParallelMPI,
// they are the ranks of VTK's vtkMPIController; otherwise this process alone
// (MPI is not even initialised, so a plain run pays nothing for it).
#ifndef Ranks_h
#define Ranks_h

#include <cstddef>
#include <string>
#include <vector>

class vtkMultiProcessController;

class Ranks
{
public:
  /** Initialises MPI (through vtkMPIController) only when mpirun launched this process. */
  Ranks(int* argc, char*** argv);
  ~Ranks();
  Ranks(const Ranks&) = delete;
  Ranks& operator=(const Ranks&) = delete;

  int Rank() const { return this->Id; }
  int Size() const { return this->Count; }

  /** Whether item `item` of a batch is this rank's: round robin, so shares differ by one at most.
   */
  bool Owns(std::size_t item) const { return static_cast<int>(item % this->Count) == this->Id; }

  /** Collective: every rank's texts, on rank 0 in rank order; nothing on the others. */
  std::vector<std::string> GatherToRoot(const std::vector<std::string>& mine) const;

  /** Collective: the largest exit code of all ranks, on every rank (one failure fails the run). */
  int WorstCode(int code) const;

  /** Collective: the largest of the ranks' values, on every rank. */
  double Maximum(double value) const;

private:
  vtkMultiProcessController* Controller = nullptr;
  int Id = 0;
  int Count = 1;
};

#endif
