// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGlobalCubeScene
 * @brief   procedural test scenes for vtkGlobalCubeRadiosity
 *
 * Generates one of the named scenes of the scene library as a vtkImageData with point arrays
 * `Source`, `Opacity` (per voxel) and `Albedo`: the reference problems (isothermal-cube,
 * burns-christon, scattering-cube, point-source) and scenes that exercise the method (wall,
 * haze-block). Scene parameters (e.g. kappa of isothermal-cube) are set with SetParameter.
 */
#ifndef vtkGlobalCubeScene_h
#define vtkGlobalCubeScene_h

#include "vtkGlobalCubeFiltersModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <map>    // For std::map
#include <string> // For std::string

class VTKGLOBALCUBEFILTERS_EXPORT vtkGlobalCubeScene : public vtkImageAlgorithm
{
public:
  static vtkGlobalCubeScene* New();
  vtkTypeMacro(vtkGlobalCubeScene, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Name of the scene. Default "haze-block".
   */
  vtkSetStdStringFromCharMacro(SceneName);
  vtkGetCharFromStdStringMacro(SceneName);
  ///@}

  ///@{
  /**
   * Voxels along each axis, up to 1024; 0 (the default) uses the scene's own default size.
   */
  vtkSetMacro(Size, int);
  vtkGetMacro(Size, int);
  ///@}

  ///@{
  /**
   * Override a numeric parameter of the scene; ClearParameters restores all defaults.
   */
  void SetParameter(const char* name, double value);
  void ClearParameters();
  ///@}

  /// The scene names, separated by spaces (for scripts and help texts).
  static std::string GetSceneNames();

protected:
  vtkGlobalCubeScene();
  ~vtkGlobalCubeScene() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string SceneName = "haze-block";
  int Size = 0;
  std::map<std::string, double> Parameters;

private:
  vtkGlobalCubeScene(const vtkGlobalCubeScene&) = delete;
  void operator=(const vtkGlobalCubeScene&) = delete;
};

#endif
