// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSMGlobalCubeArrayListDomain
 * @brief   array list of a SetInputArrayToProcess property that defaults to its named array
 *
 * The domain of the filters' array selections (XML element `GlobalCubeArrayListDomain`, in place
 * of `ArrayListDomain`). Its property's XML default is the full five-element form
 * `idx;port;connection;association;name`. Where the input has an array of that name, the
 * default is that array (as vtkSMArrayListDomain does). Where the input's arrays are not known
 * yet (a pvpython script that creates the filter before its input has run), the default keeps
 * the name, which the filter resolves when it runs, instead of the index that
 * vtkSMArrayListDomain puts there. Where the input is known and has no array of that name, an
 * optional selection (one with a none_string) defaults to none, not to the active scalars.
 */
#ifndef vtkSMGlobalCubeArrayListDomain_h
#define vtkSMGlobalCubeArrayListDomain_h

#include "vtkGlobalCubeServerManagerModule.h" // For export macro
#include "vtkSMArrayListDomain.h"

class VTKGLOBALCUBESERVERMANAGER_EXPORT vtkSMGlobalCubeArrayListDomain : public vtkSMArrayListDomain
{
public:
  static vtkSMGlobalCubeArrayListDomain* New();
  vtkTypeMacro(vtkSMGlobalCubeArrayListDomain, vtkSMArrayListDomain);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  int SetDefaultValues(vtkSMProperty* property, bool useUncheckedValues) override;

protected:
  vtkSMGlobalCubeArrayListDomain();
  ~vtkSMGlobalCubeArrayListDomain() override;

private:
  vtkSMGlobalCubeArrayListDomain(const vtkSMGlobalCubeArrayListDomain&) = delete;
  void operator=(const vtkSMGlobalCubeArrayListDomain&) = delete;
};

#endif
