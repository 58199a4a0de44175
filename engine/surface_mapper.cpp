#include "engine/surface_mapper.h"

namespace bath {

const char* mapStatusName(MapStatus status) {
  switch (status) {
    case MapStatus::Invalid: return "invalid";
    case MapStatus::Ok: return "ok";
    case MapStatus::NoFrame: return "no frame";
    case MapStatus::RegionLost: return "region lost";
    case MapStatus::TooFewPixels: return "too few valid pixels";
  }
  return "invalid";
}

}  // namespace bath
