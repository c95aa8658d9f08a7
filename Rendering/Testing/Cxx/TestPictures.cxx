// SPDX-License-Identifier: BSD-3-Clause
// The regression images (vtkTesting, threshold 10; a failing run leaves the image and its
// difference from the baseline in the temporary directory), rendered on the headless window:
//   HazeBlockRadiositySlice  haze-block's Radiosity slice, computed on the OpenGL backend
//   LoungeVolume             the lounge's radiosity volume-rendered (the paper's Fig. 11)
//   EntranceVolume           the entrance's radiosity volume-rendered (Fig. 12)
//   LoungeHierarchySlice     a lounge slice with the hierarchy's elements over it (Fig. 14)
// usage: TestPictures NAME BASELINE.png TEMPORARY_DIRECTORY
#include "vtkGlobalCubeOffscreenWindow.h"
#include "vtkGlobalCubePictures.h"
#include "vtkGlobalCubeRadiosity.h"
#include "vtkGlobalCubeScene.h"

#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTesting.h>
#include <vtksys/SystemTools.hxx>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{
struct Picture
{
  const char* Name;
  const char* Scene;
  int Size;
  int Levels;
  bool OpenGL;
};

const Picture Pictures[] = { { "HazeBlockRadiositySlice", "haze-block", 16, 0, true },
  { "LoungeVolume", "lounge", 24, 2, false }, { "EntranceVolume", "entrance", 24, 2, false },
  { "LoungeHierarchySlice", "lounge", 24, 2, false } };
} // namespace

int main(int argc, char* argv[])
{
  if (argc != 4)
  {
    std::fprintf(stderr, "usage: %s NAME BASELINE.png TEMPORARY_DIRECTORY\n", argv[0]);
    return EXIT_FAILURE;
  }
  if (std::getenv("DISPLAY"))
  {
    std::fprintf(stderr, "run this test headless (DISPLAY unset)\n");
    return EXIT_FAILURE;
  }
  const std::string name = argv[1];
  const Picture* picture = nullptr;
  for (const Picture& candidate : Pictures)
  {
    picture = name == candidate.Name ? &candidate : picture;
  }
  if (!picture)
  {
    std::fprintf(stderr, "unknown picture %s\n", name.c_str());
    return EXIT_FAILURE;
  }
  vtkNew<vtkGlobalCubeScene> scene;
  scene->SetSceneName(picture->Scene);
  scene->SetSize(picture->Size);
  vtkNew<vtkGlobalCubeRadiosity> radiosity;
  radiosity->SetInputConnection(scene->GetOutputPort());
  radiosity->SetFrameBufferSize(8);
  radiosity->SetHierarchyLevels(picture->Levels);
  radiosity->SetRadiosityThreshold(0.1);
  if (picture->OpenGL)
  {
    radiosity->SetBackendToOpenGL();
    radiosity->SetDeviceToSoftware();
  }
  else
  {
    radiosity->SetBackendToCPU();
  }
  radiosity->Update();
  vtkImageData* result = radiosity->GetOutput();
  vtkStringArray* backend =
    vtkStringArray::SafeDownCast(result->GetFieldData()->GetAbstractArray("Backend"));
  if (!backend || backend->GetValue(0) != (picture->OpenGL ? "OpenGL" : "CPU"))
  {
    std::fprintf(stderr, "the result was not computed by the backend asked for\n");
    return EXIT_FAILURE;
  }

  const bool slice = name.find("Slice") != std::string::npos;
  std::string error;
  vtkSmartPointer<vtkGlobalCubeOffscreenWindow> window;
  window.TakeReference(vtkGlobalCubeOffscreenWindow::NewHeadless(
    vtkGlobalCubeOffscreenWindow::SOFTWARE, slice ? 375 : 300, 300, &error));
  if (!window)
  {
    std::fprintf(stderr, "no headless window: %s\n", error.c_str());
    return EXIT_FAILURE;
  }
  const bool shown = slice
    ? vtkGlobalCubeAddSliceView(window, result, "Radiosity", result->GetExtent()[5] * 3 / 8, 4.0,
        picture->Levels > 0 ? radiosity->GetHierarchyOutput() : nullptr, error)
    : vtkGlobalCubeAddVolumeView(window, result, "Radiosity", "Opacity", 6.0, error);
  if (!shown)
  {
    std::fprintf(stderr, "%s\n", error.c_str());
    return EXIT_FAILURE;
  }
  window->Render();

  vtksys::SystemTools::MakeDirectory(argv[3]);
  vtkNew<vtkTesting> testing;
  testing->AddArgument("-V");
  testing->AddArgument(argv[2]);
  testing->AddArgument("-T");
  testing->AddArgument(argv[3]);
  testing->SetRenderWindow(window);
  const int outcome = testing->RegressionTest(10.0);
  return outcome == vtkTesting::PASSED ? EXIT_SUCCESS : EXIT_FAILURE;
}
