#include "vtkShadeKitAlgorithmErrors.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"

#include <algorithm>
#include <cctype>

vtkShadeKitAlgorithmErrors::vtkShadeKitAlgorithmErrors()
{
  this->Command->SetClientData(this);
  this->Command->SetCallback(
    [](vtkObject*, unsigned long event, void* self, void* message)
    {
      auto* errors = static_cast<vtkShadeKitAlgorithmErrors*>(self);
      if (errors->FirstError.empty() && message && event == vtkCommand::ErrorEvent)
      {
        errors->FirstError = Text(static_cast<const char*>(message));
      }
    });
}

vtkShadeKitAlgorithmErrors::~vtkShadeKitAlgorithmErrors() = default;

void vtkShadeKitAlgorithmErrors::Watch(vtkAlgorithm* algorithm)
{
  algorithm->AddObserver(vtkCommand::ErrorEvent, this->Command);
  algorithm->AddObserver(vtkCommand::WarningEvent, this->Command);
  algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->Command);
}

std::string vtkShadeKitAlgorithmErrors::Text(std::string text)
{
  // "ERROR: In file, line N\nvtkClass (0x...): text"; a message passed on from a helper object
  // (vtkDICOMParser) carries a prefix of its own.
  size_t cut = text.find("): ");
  while (cut != std::string::npos && (text.rfind("ERROR: In ", 0) == 0 || text.rfind("Warning: In ", 0) == 0))
  {
    text = text.substr(cut + 3);
    cut = text.find("): ");
  }
  std::replace(text.begin(), text.end(), '\n', ' ');
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
  {
    text.pop_back();
  }
  return text;
}
