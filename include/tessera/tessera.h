// tessera: a software model of the chunked 3D raster pipeline of Brown (1999).
#pragma once

#include "tessera/animation.h"
#include "tessera/batch.h"
#include "tessera/error.h"
#include "tessera/loaders.h"
#include "tessera/operation_counts.h"
#include "tessera/options.h"
#include "tessera/organisation_model.h"
#include "tessera/output_files.h"
#include "tessera/renderer.h"
#include "tessera/scene.h"
#include "tessera/stats.h"
