# placeholder: the TorchScript plugin
