from typing import Any, Dict, Iterable, List, Optional, Sequence

import numpy.typing as npt

def render_frame(
    scene_path: str,
    frame: int,
    outputs: Sequence[str] = ...,
    width: Optional[int] = ...,
    height: Optional[int] = ...,
) -> Dict[str, npt.NDArray[Any]]: ...
def render_frames(
    scene_path: str,
    frames: Iterable[int],
    client: Any,
    outputs: Sequence[str] = ...,
    width: Optional[int] = ...,
    height: Optional[int] = ...,
) -> List[Dict[str, npt.NDArray[Any]]]: ...
