// SPDX-License-Identifier: BSD-3-Clause
// The VTK filter: arrays in and out, point and cell data, outputs, bad input.
#include "vtkGlobalCubeRadiosity.h"
#include "vtkGlobalCubeScene.h"

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkExtractVOI.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace
{
/// Records the last error of the algorithms it observes.
class ErrorObserver : public vtkCommand
{
public:
  static ErrorObserver* New() { return new ErrorObserver; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    this->Message = static_cast<const char*>(data);
  }
  std::string Message;
};

vtkSmartPointer<vtkImageData> Scene(const char* name, int size)
{
  vtkNew<vtkGlobalCubeScene> scene;
  scene->SetSceneName(name);
  scene->SetSize(size);
  scene->Update();
  vtkSmartPointer<vtkImageData> image = scene->GetOutput();
  return image;
}

/// Run the filter on @p image; returns the error message ("" if none).
std::string RunFilter(vtkGlobalCubeRadiosity* filter, vtkImageData* image)
{
  vtkNew<ErrorObserver> observer;
  filter->AddObserver(vtkCommand::ErrorEvent, observer);
  filter->SetInputData(image);
  filter->SetFrameBufferSize(4);
  filter->Update();
  return observer->Message;
}

void ExpectErrorAndNoOutput(vtkImageData* image, const std::string& expected)
{
  vtkNew<vtkGlobalCubeRadiosity> filter;
  const std::string message = RunFilter(filter, image);
  EXPECT_NE(message.find(expected), std::string::npos) << "got: " << message;
  EXPECT_EQ(filter->GetOutput()->GetPointData()->GetArray("Radiosity"), nullptr);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
}
} // namespace

TEST(RadiosityFilter, ProducesTheDocumentedArraysAndOutputs)
{
  vtkNew<vtkGlobalCubeRadiosity> filter;
  ASSERT_EQ(RunFilter(filter, Scene("haze-block", 8)), "");
  vtkImageData* output = filter->GetOutput();
  for (const char* name : { "Radiosity", "IncidentRadiation", "AbsorbedPower", "Source" })
  {
    ASSERT_NE(output->GetPointData()->GetArray(name), nullptr) << name;
    EXPECT_EQ(output->GetPointData()->GetArray(name)->GetNumberOfComponents(), 1);
  }
  vtkDataArray* faces = output->GetPointData()->GetArray("RadiosityFaces");
  ASSERT_NE(faces, nullptr);
  EXPECT_EQ(faces->GetNumberOfComponents(), 6);
  EXPECT_STREQ(faces->GetComponentName(1), "+X");
  for (const char* name : { "Iterations", "Residual", "Seconds", "TotalEmittedPower",
         "TotalAbsorbedPower", "TotalEscapedPower", "EnergyBalanceError" })
  {
    EXPECT_NE(output->GetFieldData()->GetArray(name), nullptr) << name;
  }
  EXPECT_EQ(
    vtkStringArray::SafeDownCast(output->GetFieldData()->GetAbstractArray("Backend"))->GetValue(0),
    "CPU");
  vtkMultiBlockDataSet* hierarchy = filter->GetHierarchyOutput();
  ASSERT_EQ(hierarchy->GetNumberOfBlocks(), 1u);
  auto* level = vtkImageData::SafeDownCast(hierarchy->GetBlock(0));
  ASSERT_NE(level, nullptr);
  EXPECT_EQ(level->GetNumberOfCells(), 512);
  EXPECT_NE(level->GetCellData()->GetArray("IsLeaf"), nullptr);
  vtkTable* table = filter->GetConvergenceOutput();
  ASSERT_GE(table->GetNumberOfRows(), 3);
  EXPECT_NE(table->GetColumnByName("MaxUpdate"), nullptr);
  // The setup's rows first, then the sweeps.
  EXPECT_EQ(table->GetValueByName(0, "Kind").ToString(), "Setup");
  EXPECT_EQ(table->GetValueByName(1, "Kind").ToString(), "Balance");
  const vtkIdType last = table->GetNumberOfRows() - 1;
  EXPECT_NE(table->GetValueByName(last, "Kind").ToString(), "Setup");
  EXPECT_GE(table->GetValueByName(last, "Step").ToInt(), 1);
}

TEST(RadiosityFilter, CellDataGivesTheSameAnswerAsPointData)
{
  vtkSmartPointer<vtkImageData> points = Scene("haze-block", 6);
  vtkNew<vtkImageData> cells;
  cells->SetDimensions(7, 7, 7);
  cells->SetSpacing(points->GetSpacing());
  cells->SetOrigin(0, 0, 0);
  for (const char* name : { "Source", "Opacity", "Albedo" })
  {
    cells->GetCellData()->AddArray(points->GetPointData()->GetArray(name));
  }
  vtkNew<vtkGlobalCubeRadiosity> a;
  vtkNew<vtkGlobalCubeRadiosity> b;
  ASSERT_EQ(RunFilter(a, points), "");
  ASSERT_EQ(RunFilter(b, cells), "");
  vtkDataArray* ga = a->GetOutput()->GetPointData()->GetArray("IncidentRadiation");
  vtkDataArray* gb = b->GetOutput()->GetCellData()->GetArray("IncidentRadiation");
  ASSERT_NE(gb, nullptr);
  for (vtkIdType v = 0; v < ga->GetNumberOfTuples(); ++v)
  {
    EXPECT_EQ(ga->GetComponent(v, 0), gb->GetComponent(v, 0));
  }
}

TEST(RadiosityFilter, OriginAndExtentOnlyPlaceTheAnswer)
{
  // The same voxels with a non-zero origin and an extent that does not start at 0 -- as a
  // sub-extent cut out by vtkExtractVOI arrives -- give the same values, placed where the input
  // was.
  vtkSmartPointer<vtkImageData> whole = Scene("haze-block", 9);
  vtkNew<vtkExtractVOI> cut;
  cut->SetInputData(whole);
  cut->SetVOI(2, 7, 1, 6, 3, 8);
  cut->Update();
  vtkImageData* sub = cut->GetOutput();
  ASSERT_EQ(sub->GetExtent()[0], 2);
  vtkNew<vtkImageData> zeroBased;
  zeroBased->DeepCopy(sub);
  zeroBased->SetExtent(0, 5, 0, 5, 0, 5);
  vtkNew<vtkImageData> moved;
  moved->DeepCopy(sub);
  moved->SetOrigin(-3.5, 1e3, 7.25);
  vtkNew<vtkGlobalCubeRadiosity> reference;
  ASSERT_EQ(RunFilter(reference, zeroBased), "");
  for (vtkImageData* input : { sub, static_cast<vtkImageData*>(moved) })
  {
    vtkNew<vtkGlobalCubeRadiosity> filter;
    ASSERT_EQ(RunFilter(filter, input), "");
    vtkImageData* output = filter->GetOutput();
    for (int a = 0; a < 6; ++a)
    {
      EXPECT_EQ(output->GetExtent()[a], input->GetExtent()[a]);
    }
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_EQ(output->GetOrigin()[a], input->GetOrigin()[a]);
    }
    vtkDataArray* expected = reference->GetOutput()->GetPointData()->GetArray("RadiosityFaces");
    vtkDataArray* got = output->GetPointData()->GetArray("RadiosityFaces");
    ASSERT_NE(got, nullptr);
    ASSERT_EQ(got->GetNumberOfTuples(), expected->GetNumberOfTuples());
    for (vtkIdType t = 0; t < got->GetNumberOfTuples(); ++t)
    {
      for (int c = 0; c < 6; ++c)
      {
        ASSERT_EQ(got->GetComponent(t, c), expected->GetComponent(t, c)) << t;
      }
    }
  }
}

TEST(RadiosityFilter, BadInputGivesOneClearErrorAndNoOutput)
{
  {
    vtkSmartPointer<vtkImageData> image = Scene("haze-block", 4);
    image->GetPointData()->RemoveArray("Opacity");
    ExpectErrorAndNoOutput(image, "no Opacity array selected (point arrays: 'Source', 'Albedo'");
  }
  {
    vtkSmartPointer<vtkImageData> image = Scene("haze-block", 4);
    vtkDataArray* source = image->GetPointData()->GetArray("Source");
    source->SetComponent(5, 0, NAN);
    ExpectErrorAndNoOutput(
      image, "Source array 'Source' component 0 has value nan at voxel 5 (i, j, k) = (1, 1, 0)");
  }
  {
    vtkSmartPointer<vtkImageData> image = Scene("haze-block", 4);
    image->GetPointData()->GetArray("Source")->SetComponent(2, 0, -1.0);
    ExpectErrorAndNoOutput(image, "Source array 'Source' component 0 has value -1");
  }
  {
    vtkSmartPointer<vtkImageData> image = Scene("haze-block", 4);
    image->GetPointData()->GetArray("Opacity")->SetComponent(3, 0, 1.5);
    ExpectErrorAndNoOutput(image, "Opacity array 'Opacity' component 0 has value 1.5");
  }
  {
    vtkSmartPointer<vtkImageData> image = Scene("haze-block", 4);
    image->GetPointData()->GetArray("Albedo")->SetComponent(3, 0, -0.1);
    ExpectErrorAndNoOutput(image, "Albedo array 'Albedo' component 0 has value -0.1");
  }
  {
    vtkSmartPointer<vtkImageData> image = Scene("haze-block", 4);
    vtkNew<vtkFloatArray> two;
    two->SetName("Source");
    two->SetNumberOfComponents(2);
    two->SetNumberOfTuples(64);
    two->Fill(0.0);
    image->GetPointData()->AddArray(two);
    ExpectErrorAndNoOutput(image, "has 2 components: 1 (gray) or 3 (RGB) are accepted");
  }
  {
    vtkSmartPointer<vtkImageData> image = Scene("haze-block", 4);
    image->SetSpacing(0.1, 0.0, 0.1);
    ExpectErrorAndNoOutput(image, "spacing (0.1, 0, 0.1) must be finite and > 0");
  }
  {
    vtkSmartPointer<vtkImageData> image = Scene("haze-block", 4);
    vtkNew<vtkFloatArray> g;
    g->SetName("Anisotropy");
    g->SetNumberOfTuples(64);
    g->Fill(0.5f);
    g->SetValue(7, 1.0f);
    image->GetPointData()->AddArray(g);
    ExpectErrorAndNoOutput(
      image, "Anisotropy array 'Anisotropy' component 0 has value 1 at voxel 7");
  }
  {
    vtkNew<vtkImageData> empty;
    ExpectErrorAndNoOutput(empty, "the input image is empty");
  }
  {
    vtkNew<vtkGlobalCubeRadiosity> filter;
    filter->SetMemoryLimit(0.001);
    const std::string message = RunFilter(filter, Scene("haze-block", 8));
    EXPECT_NE(message.find("needs an estimated"), std::string::npos) << message;
    EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  }
  // Properties out of range are not clamped: the run says which and refuses.
  const std::vector<std::pair<std::function<void(vtkGlobalCubeRadiosity*)>, std::string>>
    properties = {
      { [](vtkGlobalCubeRadiosity* f) { f->SetFrameBufferSize(0); },
        "FrameBufferSize 0 must be between 1 and 1024" },
      { [](vtkGlobalCubeRadiosity* f) { f->SetFrameBufferSize(5000); },
        "FrameBufferSize 5000 must be between 1 and 1024" },
      { [](vtkGlobalCubeRadiosity* f) { f->SetConvergenceTolerance(0.0); },
        "ConvergenceTolerance 0 must be in (0, 1)" },
      { [](vtkGlobalCubeRadiosity* f) { f->SetAcceleration(7); }, "Acceleration 7 must be" },
      { [](vtkGlobalCubeRadiosity* f) { f->SetAlbedo(1.5); }, "Albedo 1.5 must be in [0, 1]" },
      { [](vtkGlobalCubeRadiosity* f) { f->SetRadiosityThreshold(NAN); },
        "RadiosityThreshold nan must be finite and >= 0" },
      { [](vtkGlobalCubeRadiosity* f)
        {
          // The estimate counts the largest frame buffer of any level.
          f->SetHierarchyLevels(1);
          f->SetLevelFrameBufferSize(0, 1024);
          f->SetMemoryLimit(64.0);
        },
        "needs an estimated" },
      { [](vtkGlobalCubeRadiosity* f) { f->SetLevelFrameBufferSize(1, 2048); },
        "the FrameBufferSize of level 1, 2048, must be at most 1024" },
      { [](vtkGlobalCubeRadiosity* f) { f->SetGatherLevels(0); },
        "GatherLevels 0 must be between 1 and 16" },
      { [](vtkGlobalCubeRadiosity* f) { f->SetGatherFootprint(0.1); },
        "GatherFootprint 0.1 must be between 0.25 and 64" },
    };
  for (const auto& property : properties)
  {
    vtkNew<vtkGlobalCubeRadiosity> filter;
    vtkNew<ErrorObserver> observer;
    filter->AddObserver(vtkCommand::ErrorEvent, observer);
    filter->SetInputData(Scene("haze-block", 4));
    property.first(filter);
    filter->Update();
    EXPECT_NE(observer->Message.find(property.second), std::string::npos)
      << "got: " << observer->Message;
    EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  }
}

TEST(RadiosityFilter, SameInputSameOutputAndThreadCountDoesNotChangeTheAnswer)
{
  vtkSmartPointer<vtkImageData> image = Scene("wall", 8);
  vtkNew<vtkGlobalCubeRadiosity> one;
  one->SetNumberOfThreads(1);
  vtkNew<vtkGlobalCubeRadiosity> two;
  two->SetNumberOfThreads(2);
  ASSERT_EQ(RunFilter(one, image), "");
  ASSERT_EQ(RunFilter(two, image), "");
  vtkDataArray* a = one->GetOutput()->GetPointData()->GetArray("RadiosityFaces");
  vtkDataArray* b = two->GetOutput()->GetPointData()->GetArray("RadiosityFaces");
  for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
  {
    for (int c = 0; c < 6; ++c)
    {
      EXPECT_EQ(a->GetComponent(t, c), b->GetComponent(t, c));
    }
  }
}

TEST(RadiosityFilter, AbortKeepsThePreviousOutput)
{
  vtkNew<vtkGlobalCubeRadiosity> filter;
  ASSERT_EQ(RunFilter(filter, Scene("haze-block", 6)), "");
  const double before =
    filter->GetOutput()->GetPointData()->GetArray("IncidentRadiation")->GetRange()[1];
  vtkNew<vtkCallbackCommand> abort;
  abort->SetCallback([](vtkObject* caller, unsigned long, void*, void*)
    { static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1); });
  filter->AddObserver(vtkCommand::ProgressEvent, abort);
  filter->SetFrameBufferSize(6);
  filter->Update();
  vtkDataArray* g = filter->GetOutput()->GetPointData()->GetArray("IncidentRadiation");
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->GetRange()[1], before);
  // Aborted in the middle of a hierarchical run: the previous output and hierarchy stay.
  filter->SetHierarchyLevels(2);
  filter->Update();
  g = filter->GetOutput()->GetPointData()->GetArray("IncidentRadiation");
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->GetRange()[1], before);
  EXPECT_EQ(filter->GetHierarchyOutput()->GetNumberOfBlocks(), 1u);
}
