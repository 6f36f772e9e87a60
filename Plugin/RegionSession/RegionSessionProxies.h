// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// How the client-only helpers find the proxies Python names by global id
// (private to the module).

#include "vtkSMProxy.h"
#include "vtkSMProxyManager.h"
#include "vtkSMSession.h"

namespace gve
{
namespace regionsession
{

/// The proxy of the active session with this global id (nullptr: none).
template<typename ProxyT>
ProxyT* proxyWithId(int id)
{
  vtkSMSession* session = vtkSMProxyManager::GetProxyManager()->GetActiveSession();
  return session ? ProxyT::SafeDownCast(session->GetRemoteObject(static_cast<vtkTypeUInt32>(id)))
                 : nullptr;
}

} // namespace regionsession
} // namespace gve
