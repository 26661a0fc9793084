// SPDX-License-Identifier: BSD-3-Clause
#include "vtkUrbanLensFileSet.h"

#include "vtkNew.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

vtkStandardNewMacro(vtkUrbanLensFileSet);

vtkUrbanLensFileSet::~vtkUrbanLensFileSet()
{
  // Staged but never committed: the caller gave up, so nothing stays behind.
  this->Discard();
}

std::string vtkUrbanLensFileSet::GetTemporaryMarker()
{
  return ".part" + std::to_string(::getpid());
}

bool vtkUrbanLensFileSet::RefuseFolder(const std::string& target)
{
  struct stat st;
  if (::stat(target.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    return false;
  this->ErrorMessage = target + ": cannot write: " + std::strerror(EISDIR);
  return true;
}

std::string vtkUrbanLensFileSet::Stage(const std::string& target, const std::string& extension)
{
  if (this->RefuseFolder(target))
    return std::string();
  this->Staged.emplace_back(target + GetTemporaryMarker() + extension, target);
  return this->Staged.back().first;
}

std::string vtkUrbanLensFileSet::NameTargets(const std::string& message) const
{
  const std::string marker = GetTemporaryMarker();
  std::string text = message;
  // Longest first: one temporary may begin with another's name.
  auto staged = this->Staged;
  std::sort(staged.begin(), staged.end(),
    [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
  for (const auto& file : staged)
  {
    for (std::size_t at = text.find(file.first); at != std::string::npos;
         at = text.find(file.first, at + file.second.size()))
    {
      std::size_t end = at + file.first.size();
      while (text.compare(end, marker.size(), marker) == 0)
        end += marker.size();
      text.replace(at, end - at, file.second);
    }
  }
  return text;
}

bool vtkUrbanLensFileSet::StageText(const std::string& target, const std::string& text)
{
  const std::string temporary = this->Stage(target);
  if (temporary.empty())
    return false;
  std::ofstream out(temporary, std::ios::binary);
  out << text;
  out.close();
  if (!out)
  {
    // Read errno before anything else can change it.
    this->ErrorMessage = target + ": cannot write: " + std::strerror(errno);
    std::remove(temporary.c_str());
    this->Staged.pop_back();
    return false;
  }
  return true;
}

bool vtkUrbanLensFileSet::Commit()
{
  this->NumberOfMoved = 0;
  // A folder may have taken a name since it was staged: found before
  // anything moves, the set stays whole.
  for (const auto& file : this->Staged)
    if (this->RefuseFolder(file.second))
    {
      this->Discard();
      return false;
    }
  for (const auto& file : this->Staged)
  {
    if (std::rename(file.first.c_str(), file.second.c_str()) != 0)
    {
      this->ErrorMessage = file.second + ": cannot write: " + std::strerror(errno);
      // What has moved stays; the rest goes, so no temporary is left.
      this->Staged.erase(this->Staged.begin(), this->Staged.begin() + this->NumberOfMoved);
      this->Discard();
      return false;
    }
    ++this->NumberOfMoved;
  }
  this->Staged.clear();
  this->ErrorMessage.clear();
  return true;
}

void vtkUrbanLensFileSet::Discard()
{
  for (const auto& file : this->Staged)
    std::remove(file.first.c_str());
  this->Staged.clear();
}

bool vtkUrbanLensFileSet::WriteFile(const std::string& target, const std::string& extension,
  const std::function<bool(const std::string& temporary, std::string& error)>& write,
  std::string& error)
{
  vtkNew<vtkUrbanLensFileSet> file;
  const std::string temporary = file->Stage(target, extension);
  if (temporary.empty())
  {
    error = file->GetErrorMessage();
    return false;
  }
  error.clear();
  bool written = false;
  try
  {
    written = write(temporary, error);
  }
  catch (const std::exception& e)
  {
    // OpenEXR reports failures so; `write` said what it was doing.
    error = (error.empty() ? target + ": " : error) + e.what();
  }
  if (!written)
    return false; // `file` removes the temporary as it goes
  if (!file->Commit())
  {
    error = file->GetErrorMessage();
    return false;
  }
  return true;
}

bool vtkUrbanLensFileSet::WriteText(
  const std::string& target, const std::string& text, std::string& error)
{
  vtkNew<vtkUrbanLensFileSet> file;
  if (!file->StageText(target, text) || !file->Commit())
  {
    error = file->GetErrorMessage();
    return false;
  }
  error.clear();
  return true;
}

void vtkUrbanLensFileSet::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TemporaryMarker: " << GetTemporaryMarker() << "\n";
  os << indent << "NumberOfStaged: " << this->Staged.size() << "\n";
  for (const auto& file : this->Staged)
    os << indent.GetNextIndent() << file.first << " -> " << file.second << "\n";
  os << indent << "NumberOfMoved (last commit): " << this->NumberOfMoved << "\n";
  os << indent << "ErrorMessage: " << (this->ErrorMessage.empty() ? "(none)" : this->ErrorMessage)
     << "\n";
}
