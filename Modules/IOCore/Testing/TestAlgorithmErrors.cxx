// vtkShadeKitAlgorithmErrors: the first error of a VTK algorithm, its text without VTK's prefixes.
#include "vtkShadeKitAlgorithmErrors.h"

#include "vtkImageAlgorithm.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"

#include <gtest/gtest.h>

namespace
{
// An algorithm whose update fails twice, as a VTK reader does on a bad file.
class Failing : public vtkImageAlgorithm
{
public:
  static Failing* New();
  vtkTypeMacro(Failing, vtkImageAlgorithm);

protected:
  Failing() { this->SetNumberOfInputPorts(0); }
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override
  {
    vtkErrorMacro(<< "cannot read block 3\nof the file");
    vtkErrorMacro(<< "a second error");
    return 0;
  }
};
vtkStandardNewMacro(Failing);
} // namespace

TEST(AlgorithmErrors, KeepsTheFirstErrorOnOneLineWithoutVTKsPrefix)
{
  vtkNew<Failing> algorithm;
  vtkShadeKitAlgorithmErrors errors;
  errors.Watch(algorithm);
  EXPECT_TRUE(errors.First().empty());
  algorithm->Update();
  EXPECT_EQ(errors.First(), "cannot read block 3 of the file");
}

TEST(AlgorithmErrors, StripsNestedPrefixes)
{
  EXPECT_EQ(vtkShadeKitAlgorithmErrors::Text("ERROR: In /x.cxx, line 3\nvtkA (0x1): ERROR: In /y.cxx, line 9\n"
                                             "vtkB (0x2): no pixel data\n"),
            "no pixel data");
  EXPECT_EQ(vtkShadeKitAlgorithmErrors::Text("plain (text): kept"), "plain (text): kept");
}
