from typing import Any, Dict, Iterable, List, Optional, Sequence, Union

import numpy.typing as npt

def render_frame(
    scene_path: str,
    frame: int,
    outputs: Sequence[str] = ...,
    width: Optional[int] = ...,
    height: Optional[int] = ...,
    turntable: Optional[int] = ...,
) -> Dict[str, npt.NDArray[Any]]: ...
def write_frame(
    scene_path: str,
    frame: int,
    output: str,
    outputs: Sequence[str] = ...,
    width: Optional[int] = ...,
    height: Optional[int] = ...,
    skip_existing: bool = ...,
    turntable: Optional[int] = ...,
) -> List[str]: ...
def render_frames(
    scene_path: str,
    frames: Iterable[int],
    client: Any,
    outputs: Sequence[str] = ...,
    width: Optional[int] = ...,
    height: Optional[int] = ...,
    output: Optional[str] = ...,
    skip_existing: bool = ...,
    turntable: Optional[int] = ...,
) -> Union[List[Dict[str, npt.NDArray[Any]]], List[List[str]]]: ...
