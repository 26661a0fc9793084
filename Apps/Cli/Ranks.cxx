// SPDX-License-Identifier: BSD-3-Clause
#include "Ranks.h"

#include <cstdlib>

#ifdef URBANLENS_HAVE_MPI
#include "vtkCommunicator.h"
#include "vtkMPIController.h"
#include "vtkMultiProcessStream.h"
#endif

namespace
{
#ifdef URBANLENS_HAVE_MPI
// Open MPI's and PMI's launch variables: set by mpirun (or srun) only.
bool LaunchedByMpirun()
{
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
}
#endif
}

Ranks::Ranks(int* argc, char*** argv)
{
#ifdef URBANLENS_HAVE_MPI
  if (LaunchedByMpirun())
  {
    vtkMPIController* controller = vtkMPIController::New();
    controller->Initialize(argc, argv);
    vtkMultiProcessController::SetGlobalController(controller);
    this->Controller = controller;
    this->Id = controller->GetLocalProcessId();
    this->Count = controller->GetNumberOfProcesses();
  }
#else
  (void)argc;
  (void)argv;
#endif
}

Ranks::~Ranks()
{
#ifdef URBANLENS_HAVE_MPI
  if (this->Controller)
  {
    this->Controller->Finalize();
    vtkMultiProcessController::SetGlobalController(nullptr);
    this->Controller->Delete();
  }
#endif
}

std::vector<std::string> Ranks::GatherToRoot(const std::vector<std::string>& mine) const
{
  if (!this->Controller)
    return mine;
  std::vector<std::string> all;
#ifdef URBANLENS_HAVE_MPI
  vtkMultiProcessStream send;
  send << static_cast<int>(mine.size());
  for (const std::string& text : mine)
    send << text;
  std::vector<vtkMultiProcessStream> received;
  this->Controller->Gather(send, received, 0);
  for (vtkMultiProcessStream& stream : received)
  {
    int n = 0;
    stream >> n;
    for (int k = 0; k < n; ++k)
    {
      std::string text;
      stream >> text;
      all.push_back(text);
    }
  }
#endif
  return all;
}

int Ranks::WorstCode(int code) const
{
  if (!this->Controller)
    return code;
  int worst = code;
#ifdef URBANLENS_HAVE_MPI
  this->Controller->AllReduce(&code, &worst, 1, vtkCommunicator::MAX_OP);
#endif
  return worst;
}

double Ranks::Maximum(double value) const
{
  if (!this->Controller)
    return value;
  double largest = value;
#ifdef URBANLENS_HAVE_MPI
  this->Controller->AllReduce(&value, &largest, 1, vtkCommunicator::MAX_OP);
#endif
  return largest;
}
