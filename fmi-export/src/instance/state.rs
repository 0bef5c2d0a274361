//! FMU states: snapshots, their restoration and their serialized form.

use super::{Instance, Snapshot, Status};
use crate::model::Model;

impl<M: Model> Instance<M> {
    /// `fmi2GetFMUstate`.
    pub fn snapshot(&mut self) -> Result<Snapshot<M>, Status> {
        if !self.allowed("fmi2GetFMUstate") {
            return Err(Status::Error);
        }
        Ok(self.state.clone())
    }

    /// `fmi2SetFMUstate`.
    pub fn restore(&mut self, s: &Snapshot<M>) -> Status {
        if !self.allowed("fmi2SetFMUstate") {
            return Status::Error;
        }
        if s.guid != self.state.guid {
            return self.error("fmi2SetFMUstate: the state belongs to another FMU");
        }
        self.state = s.clone();
        Status::Ok
    }

    /// `fmi2SerializeFMUstate`'s bytes (postcard keeps every f64 bit for bit).
    pub fn serialize(&mut self, s: &Snapshot<M>) -> Result<Vec<u8>, Status> {
        postcard::to_stdvec(s).map_err(|e| self.error(&format!("fmi2SerializeFMUstate: {e}")))
    }

    /// `fmi2DeSerializeFMUstate`: refuses bytes of another FMU or a damaged buffer.
    pub fn deserialize(&mut self, bytes: &[u8]) -> Result<Snapshot<M>, Status> {
        if !self.allowed("fmi2DeSerializeFMUstate") {
            return Err(Status::Error);
        }
        match postcard::from_bytes::<Snapshot<M>>(bytes) {
            Ok(s) if s.guid == self.state.guid => Ok(s),
            Ok(_) => Err(self.error("fmi2DeSerializeFMUstate: the state belongs to another FMU")),
            Err(e) => Err(self.error(&format!("fmi2DeSerializeFMUstate: damaged state: {e}"))),
        }
    }
}
