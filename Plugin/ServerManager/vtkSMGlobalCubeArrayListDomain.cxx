// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSMGlobalCubeArrayListDomain.h"

#include "vtkObjectFactory.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMStringVectorProperty.h"

vtkStandardNewMacro(vtkSMGlobalCubeArrayListDomain);

vtkSMGlobalCubeArrayListDomain::vtkSMGlobalCubeArrayListDomain() = default;

vtkSMGlobalCubeArrayListDomain::~vtkSMGlobalCubeArrayListDomain() = default;

int vtkSMGlobalCubeArrayListDomain::SetDefaultValues(
  vtkSMProperty* property, bool useUncheckedValues)
{
  vtkSMStringVectorProperty* selection = vtkSMStringVectorProperty::SafeDownCast(property);
  const char* name = selection ? selection->GetDefaultValue(4) : nullptr;
  if (!name || selection->GetNumberOfElements() != 5)
  {
    return this->Superclass::SetDefaultValues(property, useUncheckedValues);
  }
  const char* none = this->GetNoneString();
  const unsigned int arrays = this->GetNumberOfStrings() - (none ? 1 : 0);
  unsigned int index = 0;
  if (arrays > 0 && this->IsInDomain(name, index))
  {
    // The named array: the superclass also takes its association from the input.
    return this->Superclass::SetDefaultValues(property, useUncheckedValues);
  }
  vtkSMPropertyHelper helper(property);
  helper.SetUseUnchecked(useUncheckedValues);
  if (arrays == 0)
  {
    helper.Set(3, selection->GetDefaultValue(3));
    helper.Set(4, name);
    return 1;
  }
  if (none)
  {
    helper.Set(4, none);
    return 1;
  }
  return this->Superclass::SetDefaultValues(property, useUncheckedValues);
}

void vtkSMGlobalCubeArrayListDomain::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
