// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Shared by the VTK pipeline tests (not a test itself: the tests are Cxx/Test*.cxx):
// a CHECK that counts failures instead of stopping at the first, and a log of the
// error messages an algorithm reports, so a test can assert what a user would read.
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkObject.h>

#include <cstdio>
#include <string>

namespace pipelinetest
{
inline int failures = 0;

// Collects the error messages an algorithm reports.
struct ErrorLog
{
  std::string Text;
  vtkNew<vtkCallbackCommand> Callback;
  explicit ErrorLog(vtkObject* watched)
  {
    Callback->SetClientData(this);
    Callback->SetCallback([](vtkObject*, unsigned long, void* self, void* message) {
      static_cast<ErrorLog*>(self)->Text += static_cast<const char*>(message);
    });
    watched->AddObserver(vtkCommand::ErrorEvent, Callback);
  }
  bool Has(const std::string& part) const { return this->Text.find(part) != std::string::npos; }
};
} // namespace pipelinetest

#define CHECK(cond)                                                                                \
  do                                                                                               \
  {                                                                                                \
    if (!(cond))                                                                                   \
    {                                                                                              \
      std::fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond);                \
      ++pipelinetest::failures;                                                                    \
    }                                                                                              \
  } while (0)
