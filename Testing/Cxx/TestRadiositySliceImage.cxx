// SPDX-License-Identifier: BSD-3-Clause
// The first regression image: the middle z slice of haze-block's Radiosity, computed with the
// OpenGL backend and colour-mapped, rendered on the headless window and compared with its baseline
// by vtkTesting (usage: TestRadiositySliceImage BASELINE.png TEMPORARY_DIRECTORY).
#include "vtkGlobalCubeOffscreenWindow.h"
#include "vtkGlobalCubeRadiosity.h"
#include "vtkGlobalCubeScene.h"

#include <vtkCamera.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkImageProperty.h>
#include <vtkImageSlice.h>
#include <vtkImageSliceMapper.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTesting.h>
#include <vtksys/SystemTools.hxx>

#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::fprintf(stderr, "usage: %s BASELINE.png TEMPORARY_DIRECTORY\n", argv[0]);
    return EXIT_FAILURE;
  }
  if (std::getenv("DISPLAY"))
  {
    std::fprintf(stderr, "run this test headless (DISPLAY unset)\n");
    return EXIT_FAILURE;
  }
  vtkNew<vtkGlobalCubeScene> scene;
  scene->SetSceneName("haze-block");
  scene->SetSize(16);
  vtkNew<vtkGlobalCubeRadiosity> radiosity;
  radiosity->SetInputConnection(scene->GetOutputPort());
  radiosity->SetBackendToOpenGL();
  radiosity->SetDeviceToSoftware();
  radiosity->SetFrameBufferSize(8);
  radiosity->Update();
  vtkImageData* result = radiosity->GetOutput();
  vtkStringArray* backend =
    vtkStringArray::SafeDownCast(result->GetFieldData()->GetAbstractArray("Backend"));
  if (!backend || backend->GetValue(0) != "OpenGL")
  {
    std::fprintf(stderr, "the slice was not computed by the OpenGL backend\n");
    return EXIT_FAILURE;
  }
  result->GetPointData()->SetActiveScalars("Radiosity");
  double range[2];
  result->GetPointData()->GetArray("Radiosity")->GetRange(range);

  vtkNew<vtkLookupTable> colours;
  // Logarithmic: the light is three orders of magnitude brighter than the lit haze.
  colours->SetScaleToLog10();
  colours->SetTableRange(1e-3 * range[1], range[1]);
  colours->SetHueRange(0.667, 0.0); // blue (dark) to red (bright)
  colours->Build();
  vtkNew<vtkImageSliceMapper> mapper;
  mapper->SetInputData(result);
  mapper->SetOrientationToZ();
  mapper->SetSliceNumber(result->GetExtent()[5] / 2);
  vtkNew<vtkImageSlice> slice;
  slice->SetMapper(mapper);
  slice->GetProperty()->SetLookupTable(colours);
  slice->GetProperty()->UseLookupTableScalarRangeOn();
  slice->GetProperty()->SetInterpolationTypeToNearest();
  vtkNew<vtkRenderer> renderer;
  renderer->AddViewProp(slice);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->ParallelProjectionOn();
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.4);

  std::string error;
  vtkSmartPointer<vtkGlobalCubeOffscreenWindow> window;
  window.TakeReference(vtkGlobalCubeOffscreenWindow::NewHeadless(
    vtkGlobalCubeOffscreenWindow::SOFTWARE, 300, 300, &error));
  if (!window)
  {
    std::fprintf(stderr, "no headless window: %s\n", error.c_str());
    return EXIT_FAILURE;
  }
  window->AddRenderer(renderer);
  window->Render();

  // vtkTesting compares the window with the baseline; a failing run leaves the image and the
  // difference image in the temporary directory.
  vtksys::SystemTools::MakeDirectory(argv[2]);
  vtkNew<vtkTesting> testing;
  testing->AddArgument("-V");
  testing->AddArgument(argv[1]);
  testing->AddArgument("-T");
  testing->AddArgument(argv[2]);
  testing->SetRenderWindow(window);
  const int outcome = testing->RegressionTest(10.0);
  return outcome == vtkTesting::PASSED ? EXIT_SUCCESS : EXIT_FAILURE;
}
